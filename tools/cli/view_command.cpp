#include <iostream>

#include "cli/commands.h"
#include "io/image_file.h"
#include "job/default_scene.h"
#include "viewer/viewer.h"

namespace facetray::cli {

namespace {

struct ViewOptions {
    std::string scene;  // empty: the built-in default scene
    std::string screenshot;
    uint32_t frames = 0;
    std::string script;
    bool noWidgets = false;
    job::SceneOverrides overrides;
};

void runView(const ViewOptions& options) {
    if (options.frames > 0 && options.screenshot.empty())
        throw std::runtime_error("--frames needs --screenshot OUT.png (where the last frame is saved)");
    if (!options.script.empty() && (!options.screenshot.empty() || options.frames > 0))
        throw std::runtime_error("--script takes its screenshots from its own events; leave out --screenshot and --frames");
    if (!options.screenshot.empty()) io::formatForPath(options.screenshot);  // refuse a bad extension first
    scene::Scene scene = options.scene.empty() ? job::defaultScene() : scene::loadScene(options.scene);
    job::applyOverrides(scene, options.overrides);
    viewer::ViewerOptions viewerOptions;
    viewerOptions.screenshot = options.screenshot;
    viewerOptions.script = options.script;
    viewerOptions.widgets = !options.noWidgets;
    // A screenshot without a frame count is the first frame.
    viewerOptions.frames = options.screenshot.empty() ? 0 : std::max(options.frames, 1u);
    const uint32_t messages = viewer::runViewer(std::move(scene), viewerOptions);
    if (messages > 0) throw std::runtime_error("the Vulkan validation layer reported " + std::to_string(messages) + " messages");
}

}  // namespace

Command addViewCommand(CLI::App& app) {
    auto options = std::make_shared<ViewOptions>();
    CLI::App* view = app.add_subcommand("view", "Show a scene in a window with widgets and its attribute views: drag to "
                                                "orbit, shift-drag to pan, wheel to zoom; in an attribute view drag to "
                                                "brush, Ctrl-drag to set the brush's outer interval (smooth brush), "
                                                "right-click to remove the brush (keys and widgets in docs/viewer.md)");
    view->add_option("scene", options->scene,
                     "Scene file (JSON, see docs/scene-format.md); without one, a built-in scene of a generated "
                     "polyhedral mesh");
    view->add_option("--screenshot", options->screenshot,
                     "Save the window's picture here (.png or .exr) after --frames frames, then exit");
    view->add_option("--frames", options->frames, "Frames to show before the screenshot (default 1)")
        ->check(CLI::Range(1u, 100000u));
    view->add_option("--script", options->script,
                     "Replay the mouse and key events of this JSON list (format in docs/viewer.md), then exit")
        ->check(CLI::ExistingFile);
    view->add_flag("--no-widgets", options->noWidgets,
                   "Hide the widgets: the window (and its screenshots) shows exactly what facetray render writes");
    addSceneOverrideOptions(*view, options->overrides);
    return [options] { runView(*options); };
}

}  // namespace facetray::cli
