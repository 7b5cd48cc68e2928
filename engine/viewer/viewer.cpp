#include "viewer/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/context.h"
#include "job/mesh_source.h"
#include "job/progress.h"
#include "job/renderer.h"
#include "job/volume_source.h"
#include "lines/table_source.h"
#include "viewer/camera_controls.h"
#include "viewer/control_panel.h"
#include "viewer/event_script.h"
#include "viewer/swapchain.h"
#include "viewer/ui_overlay.h"
#include "viewer/view_brush.h"
#include "viewer/window.h"

namespace facetray::viewer {

namespace {

gpu::ContextOptions presentingTo(const Window& window) {
    gpu::ContextOptions options = gpu::ContextOptions::fromEnvironment();
    options.presentation = gpu::ContextOptions::Presentation{
        window.requiredInstanceExtensions(), [&window](VkInstance instance) { return window.createSurface(instance); }};
    return options;
}

class Viewer {
public:
    Viewer(scene::Scene scene, const ViewerOptions& options)
        : scene_(std::move(scene)),
          options_(options),
          window_("facetray", scene_.render.width * viewCount(scene_), scene_.render.height),
          context_(presentingTo(window_)),
          swapchain_(context_, window_.framebufferSize()),
          script_(options.script.empty() ? std::vector<ScriptEvent>{} : loadEventScript(options.script)),
          fitRange_(!scene_.transferRangeGiven) {
        glfwGetCursorPos(window_.handle(), &cursorX_, &cursorY_);
        glfwSetWindowUserPointer(window_.handle(), this);
        glfwSetCursorPosCallback(window_.handle(), [](GLFWwindow* w, double x, double y) { self(w).onCursor(x, y); });
        glfwSetScrollCallback(window_.handle(), [](GLFWwindow* w, double, double dy) { self(w).onScroll(dy); });
        glfwSetMouseButtonCallback(window_.handle(), [](GLFWwindow* w, int button, int action, int mods) {
            const bool shift = (mods & GLFW_MOD_SHIFT) != 0, ctrl = (mods & GLFW_MOD_CONTROL) != 0;
            if (button == GLFW_MOUSE_BUTTON_LEFT) self(w).onButton(MouseButton::Left, action == GLFW_PRESS, shift, ctrl);
            else if (button == GLFW_MOUSE_BUTTON_RIGHT) self(w).onButton(MouseButton::Right, action == GLFW_PRESS, shift, ctrl);
        });
        glfwSetKeyCallback(window_.handle(),
                           [](GLFWwindow* w, int key, int, int action, int) { self(w).onKey(key, action); });
        glfwSetWindowRefreshCallback(window_.handle(), [](GLFWwindow* w) { self(w).presentDue_ = true; });
        if (options_.widgets) ui_ = std::make_unique<UiOverlay>(context_, window_, swapchain_);
    }

    uint32_t run() {
        uint32_t framesShown = 0;
        while (!window_.closeRequested()) {
            const bool idle =
                options_.frames == 0 && !scripted() && !rebuildDue_ && !cameraDue_ && !opticsDue_ && !presentDue_;
            if (loading()) glfwWaitEventsTimeout(0.1);
            else if (idle && moving_) glfwWaitEventsTimeout(kRestSeconds);
            else if (idle && ui_) glfwWaitEventsTimeout(0.25);  // the widgets follow the cursor: redraw them
            else if (idle) glfwWaitEvents();
            else glfwPollEvents();
            if (moving_ && !scripted() && secondsSince(lastMotion_) >= kRestSeconds) {
                moving_ = false;  // the mouse rests: the full-quality picture
                renderDue_ = true;
            }
            if (ui_ && !scripted()) presentDue_ = true;  // a script shows a picture per event
            const VkExtent2D size = window_.framebufferSize();
            if (size.width == 0 || size.height == 0) continue;  // minimised
            if (size.width != swapchain_.extent().width || size.height != swapchain_.extent().height) {
                swapchain_.recreate(size);
                rebuildDue_ = true;
            }
            if (loading() && !finishRebuild()) {
                showProgress();
                continue;
            }
            if (rebuildDue_) {
                startRebuild();
                continue;
            }
            // One scripted event at a time, once the previous one's picture is shown.
            if (scripted() && !rebuildDue_ && !cameraDue_ && !renderDue_ && !presentDue_) {
                if (framesToWait_ > 0) {
                    --framesToWait_;
                    renderDue_ = true;
                } else if (next_ < script_.size()) {
                    replay(script_[next_++]);
                } else {
                    break;  // the script is done
                }
            }
            if (rebuildDue_) continue;  // the script asked for a new renderer
            if (cameraDue_) {
                cameraStale_ = true;
                cameraDue_ = false;
                renderDue_ = true;
            }
            if (opticsDue_) {
                applyOptics();
                renderDue_ = true;
            }
            if (options_.frames > 0 || renderDue_) {
                renderPicture();
                renderDue_ = false;
                presentDue_ = true;
            }
            if (!presentDue_) continue;
            const bool last = options_.frames > 0 && framesShown + 1 == options_.frames;
            const bool capture = last || screenshotDue_;
            io::RgbaImage shown;
            Swapchain::Overlay overlay;
            if (ui_) {
                ui_->beginFrame();
                takeEdit(panel_.draw(scene_, choices_ ? *choices_ : PanelChoices{}, lastFrame_, !lastFrameMoving_));
                overlay = ui_->endFrame();
                lastOverlay_ = overlay;
            }
            if (!swapchain_.present(picture_, capture ? &shown : nullptr, overlay)) {
                swapchain_.recreate(window_.framebufferSize());
                rebuildDue_ = true;
                continue;
            }
            presentDue_ = false;
            ++framesShown;
            if (capture) saveScreenshot(shown);
            if (last) break;
        }
        return context_.validationMessageCount();
    }

private:
    static Viewer& self(GLFWwindow* window) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

    // How long the mouse must rest before the full-quality picture is rendered.
    static constexpr double kRestSeconds = 0.3;

    static double secondsSince(std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }

    // While the camera moves, the renderer draws at render.quality low (half resolution, one
    // depth layer, linear sampling; thesis §2.3.3.2; Renderer::setQuality) where that is
    // cheaper: a polyhedral mesh ray cast at high quality. --frames replays at full quality, so
    // that it is repeatable; a script says when the mouse rests (a drag with "rest": false).
    bool lowQualityHelps() const {
        return options_.frames == 0 && scene_.views.empty() && !scene_.lines && !job::isVolumeSource(scene_.data.path) &&
               scene_.render.method != scene::RenderMethod::Splats && scene_.render.quality == scene::Quality::High;
    }

    void noteMotion() {
        if (scripted() || !lowQualityHelps()) return;
        moving_ = true;
        lastMotion_ = std::chrono::steady_clock::now();
    }

    // The picture: low quality while moving; at rest full quality, shown progressively (every
    // eighth of the bricks) where a person is watching.
    void renderPicture() {
        if (cameraStale_) renderer_->setCamera(scene_.camera);
        cameraStale_ = false;
        renderer_->setQuality(moving_ ? scene::Quality::Low : scene_.render.quality);
        lastFrameMoving_ = moving_;
        if (moving_ || options_.frames > 0 || scripted()) {
            lastFrame_ = renderer_->renderFrame(picture_, false);
            return;
        }
        const job::BrickCounts bricks = renderer_->memory().bricks;
        const uint32_t total = bricks.unstructured + bricks.structured + bricks.empty;
        lastFrame_ = renderer_->renderProgressive(picture_, std::max(1u, total / 8),
                                                  [this](const io::RgbaImage& partial, uint32_t done, uint32_t all) {
                                                      if (done == all) return;  // the loop shows the whole frame
                                                      swapchain_.present(partial, nullptr, lastOverlay_);
                                                      glfwPollEvents();
                                                  });
    }

    // The panel's change: new data makes a new renderer, new optics are applied to the renderer
    // (setOptics). A range the user sets stays over time steps; a new field's is fitted.
    void takeEdit(const PanelEdit& edit) {
        if (edit.range) fitRange_ = false;
        if (edit.field) fitRange_ = true;
        if (edit.time) refitRange();
        if (edit.data) rebuildDue_ = true;
        else if (edit.optics) opticsDue_ = true;
    }

    // A new time step takes its own range, as `facetray render --time` does, unless the scene
    // or the user set one.
    void refitRange() {
        if (fitRange_) scene_.transferRangeGiven = false;
    }

    // Optics a renderer cannot take (a boundary on a regular volume, ...) are refused, and the
    // scene goes back to the optics it shows.
    void applyOptics() {
        opticsDue_ = false;
        try {
            renderer_->setOptics(scene_);
            job::copyOptics(scene_, shownOptics_);
        } catch (const std::runtime_error& e) {
            std::cerr << "facetray view: " << e.what() << "\n";
            job::copyOptics(shownOptics_, scene_);
            renderer_->setOptics(scene_);
        }
    }

    static uint32_t viewCount(const scene::Scene& scene) { return std::max<uint32_t>(1, uint32_t(scene.views.size())); }

    bool scripted() const { return !script_.empty(); }

    // A new size or time step makes a new renderer; a new camera only moves it (setCamera).
    // The renderer is built on a worker thread (loading, bricks, TSFSL), so that the window
    // keeps drawing; the input waits until it is done.
    void startRebuild() {
        scene_.render.width = std::max(1u, swapchain_.extent().width / viewCount(scene_));
        scene_.render.height = swapchain_.extent().height;
        renderer_.reset();
        rebuildDue_ = opticsDue_ = false;
        loadStart_ = std::chrono::steady_clock::now();
        progressFrames_ = 0;
        loading_ = std::async(std::launch::async, [this, scene = scene_]() mutable {
            std::unique_ptr<job::Renderer> renderer = job::makeRenderer(context_, scene);
            return Loaded{std::move(renderer), std::move(scene)};
        });
    }

    bool loading() const { return loading_.valid(); }

    // The renderer once it is built, with the scene as it filled it in (camera framing,
    // transfer range); rethrows what the worker threw.
    bool finishRebuild() {
        if (loading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
        Loaded loaded = loading_.get();
        renderer_ = std::move(loaded.renderer);
        scene_ = std::move(loaded.scene);
        job::copyOptics(scene_, shownOptics_);
        cameraStale_ = false;
        renderDue_ = true;
        if (ui_) choices();
        updateTitle();
        if (progressFrames_ > 0)
            std::cout << "built the renderer in " << secondsSince(loadStart_) << " s, " << progressFrames_
                      << " progress frames shown meanwhile\n";
        return true;
    }

    // While the worker builds: the last picture (or the background) with the step it is on.
    void showProgress() {
        const std::string step = job::currentProgressStep();
        const double seconds = secondsSince(loadStart_);
        const VkExtent2D extent = swapchain_.extent();
        if (picture_.width != extent.width || picture_.height != extent.height) {
            picture_ = io::RgbaImage{extent.width, extent.height, std::vector<float>(size_t(extent.width) * extent.height * 4)};
            for (size_t p = 0; p < picture_.pixels.size(); p += 4)
                for (int c = 0; c < 3; ++c) picture_.pixels[p + c] = scene_.render.background[c];
        }
        Swapchain::Overlay overlay;
        if (ui_) {
            ui_->beginFrame();
            drawProgress(step, seconds);
            overlay = ui_->endFrame();
        }
        glfwSetWindowTitle(window_.handle(), ("facetray: " + (step.empty() ? std::string("loading") : step)).c_str());
        swapchain_.present(picture_, nullptr, overlay);
        ++progressFrames_;
    }

    void updateTitle() {
        std::string title = "facetray: " + (scene_.file.empty() ? std::string("built-in scene") : scene_.file.filename().string());
        if (!scene_.data.time.empty()) title += ", time " + scene_.data.time;
        glfwSetWindowTitle(window_.handle(), title.c_str());
    }

    void onCursor(double x, double y) {
        if ((ui_ && ui_->wantsMouse()) || loading()) {  // over a widget, or waiting for the renderer
            cursorX_ = x;
            cursorY_ = y;
            return;
        }
        GLFWwindow* w = window_.handle();
        const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                           glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) moveCursor(x, y, MouseButton::Middle, shift);
        else if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) moveCursor(x, y, MouseButton::Left, shift);
        else moveCursor(x, y, std::nullopt, shift);
    }

    // The cursor moved to (x, y) with `held` down: the camera follows a drag over the volume view.
    void moveCursor(double x, double y, std::optional<MouseButton> held, bool shift) {
        const float dx = float(x - cursorX_), dy = float(y - cursorY_);
        cursorX_ = x;
        cursorY_ = y;
        if ((dx == 0.0f && dy == 0.0f) || !held || !overVolumeView(x)) return;
        const uint32_t height = swapchain_.extent().height;
        if (*held == MouseButton::Middle || (*held == MouseButton::Left && shift)) pan(scene_.camera, dx, dy, height);
        else if (*held == MouseButton::Left) orbit(scene_.camera, dx, dy, height);
        else return;
        cameraDue_ = true;
        noteMotion();
    }

    // Attribute views sit beside the volume view, each render.width wide.
    bool overVolumeView(double x) const {
        if (scene_.views.empty()) return true;
        const size_t view = std::min(scene_.views.size() - 1, size_t(std::max(0.0, x) / scene_.render.width));
        return !scene_.views[view];
    }

    // What a button does is decided when it is let go, with the keys held when it went down.
    void onButton(MouseButton button, bool pressed, bool shift, bool ctrl) {
        if (pressed) {
            if ((ui_ && ui_->wantsMouse()) || loading()) return;
            press_ = Press{button, glm::vec2(cursorX_, cursorY_), shift, ctrl};
        } else if (press_ && press_->button == button) {
            released(button, press_->at, glm::vec2(cursorX_, cursorY_), press_->shift, press_->ctrl);
            press_.reset();
        }
    }

    // A right click moves less than this between press and release.
    static constexpr float kClickPixels = 3.0f;

    // Over an attribute view: a left drag brushes it (with Ctrl its brushes' outer interval: a
    // smooth brush), a right click removes its brush under the cursor.
    void released(MouseButton button, glm::vec2 from, glm::vec2 to, bool shift, bool ctrl) {
        if (button == MouseButton::Left && !shift) brush(from, to, ctrl ? BrushInterval::Outer : BrushInterval::Inner);
        else if (button == MouseButton::Right && glm::length(to - from) <= kClickPixels) unbrush(from);
    }

    // The attribute view under pixel column x, if any (the last one reaches the window's edge).
    std::optional<size_t> attributeViewAt(float x) const {
        if (overVolumeView(x)) return std::nullopt;
        return std::min(scene_.views.size() - 1, size_t(std::max(0.0f, x) / float(scene_.render.width)));
    }

    void brush(glm::vec2 from, glm::vec2 to, BrushInterval interval) {
        const std::optional<size_t> view = attributeViewAt(from.x);
        if (!view) return;
        const glm::vec2 origin(float(*view * scene_.render.width), 0.0f);
        static const std::vector<std::string> noSteps;
        try {
            // A time series' x axis is the data's time steps: the mesh is read for their names.
            const bool series = scene_.views[*view]->view == "time_series";
            if (std::optional<AppliedBrush> applied = applyViewBrush(scene_, *view, from - origin, to - origin, interval,
                                                                     series ? dataTimeSteps() : noSteps)) {
                std::cout << "brush " << applied->description << "\n";
                rebuildDue_ = true;  // the DOI changes every view
            }
        } catch (const std::runtime_error& e) {
            std::cerr << "facetray view: " << e.what() << "\n";
        }
    }

    void unbrush(glm::vec2 at) {
        const std::optional<size_t> view = attributeViewAt(at.x);
        if (!view) return;
        const glm::vec2 origin(float(*view * scene_.render.width), 0.0f);
        if (std::optional<AppliedBrush> removed = removeViewBrush(scene_, *view, at - origin)) {
            std::cout << "unbrush " << removed->description << "\n";
            rebuildDue_ = true;
        }
    }

    void onScroll(double steps) {
        if (!overVolumeView(cursorX_) || loading()) return;
        zoom(scene_.camera, float(std::pow(1.1, steps)));
        cameraDue_ = true;
        noteMotion();
    }

    void replay(const ScriptEvent& event) {
        switch (event.type) {
            case ScriptEvent::Type::MouseDrag:
                moveCursor(event.from.x, event.from.y, std::nullopt, event.shift);
                for (uint32_t i = 1; i <= event.steps; ++i) {
                    const glm::vec2 p = event.from + (event.to - event.from) * (float(i) / float(event.steps));
                    moveCursor(p.x, p.y, event.button, event.shift);
                }
                released(event.button, event.from, event.to, event.shift, event.ctrl);
                if (!event.rest && cameraDue_ && lowQualityHelps()) moving_ = true;
                break;
            case ScriptEvent::Type::Rest:
                renderDue_ |= moving_;
                moving_ = false;
                break;
            case ScriptEvent::Type::Scroll:
                moveCursor(event.at.x, event.at.y, std::nullopt, false);
                onScroll(event.scroll);
                break;
            case ScriptEvent::Type::Key: onKey(event.key, GLFW_PRESS); break;
            case ScriptEvent::Type::WaitFrames: framesToWait_ = event.frames; break;
            case ScriptEvent::Type::Screenshot:
                screenshotPath_ = event.path;
                screenshotDue_ = true;
                presentDue_ = true;
                break;
        }
    }

    void onKey(int key, int action) {
        if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
        if (ui_ && ui_->wantsKeyboard()) return;
        if (loading() && key != GLFW_KEY_Q && key != GLFW_KEY_ESCAPE) return;
        switch (key) {
            case GLFW_KEY_LEFT_BRACKET: stepTime(-1); break;
            case GLFW_KEY_RIGHT_BRACKET: stepTime(+1); break;
            case GLFW_KEY_P:
            case GLFW_KEY_F12:
                screenshotDue_ = true;
                presentDue_ = true;
                break;
            case GLFW_KEY_Q:
            case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE); break;
            default: break;
        }
    }

    // What a mesh offers to the widgets: its time steps and scalar fields (a volume or a
    // table has neither), from the renderer's catalog where there is one (the mesh is read
    // again only before the first renderer exists).
    PanelChoices panelChoices() const {
        PanelChoices choices;
        if (job::isVolumeSource(scene_.data.path) || lines::isTableSource(scene_.data.path) || scene_.lines)
            return choices;
        std::optional<mesh::Mesh> read;
        const mesh::FieldCatalog* fields = renderer_ ? renderer_->meshFields() : nullptr;
        if (!fields) fields = &read.emplace(job::loadMesh(scene_.data.path)).fields;
        choices.timeSteps = fields->timeSteps;
        for (const mesh::FieldInfo& field : fields->scalarFields()) choices.fields.push_back(field.name);
        return choices;
    }

    // The data's time steps and fields, found once: with the widgets when the first renderer is
    // built, otherwise when first needed (a time step, a time-series brush).
    const PanelChoices& choices() {
        if (!choices_) choices_ = panelChoices();
        return *choices_;
    }
    const std::vector<std::string>& dataTimeSteps() { return choices().timeSteps; }

    void stepTime(int direction) {
        if (job::isVolumeSource(scene_.data.path) || scene_.lines) return;  // no time steps
        const std::vector<std::string>& timeSteps = dataTimeSteps();
        if (timeSteps.size() < 2) return;
        auto current = std::find(timeSteps.begin(), timeSteps.end(), scene_.data.time);
        // A scene without a time step shows the last one (job::loadSceneField).
        long index = current == timeSteps.end() ? long(timeSteps.size()) - 1 : long(current - timeSteps.begin());
        const long next = std::clamp(index + direction, 0L, long(timeSteps.size()) - 1);
        if (next == index) return;
        scene_.data.time = timeSteps[size_t(next)];
        refitRange();
        rebuildDue_ = true;
    }

    void saveScreenshot(const io::RgbaImage& shown) {
        std::filesystem::path path = screenshotPath_.empty() ? options_.screenshot : screenshotPath_;
        screenshotPath_.clear();
        if (path.empty()) path = "facetray-screenshot-" + std::to_string(++screenshots_) + ".png";
        io::writeImage(path, shown);
        screenshotDue_ = false;
        std::cout << "wrote " << std::filesystem::absolute(path).string() << " (" << shown.width << "x" << shown.height
                  << ")\n";
    }

    scene::Scene scene_;
    ViewerOptions options_;
    Window window_;
    gpu::Context context_;
    Swapchain swapchain_;
    std::unique_ptr<job::Renderer> renderer_;
    bool moving_ = false, cameraStale_ = false;  // moving: render.quality low
    std::chrono::steady_clock::time_point lastMotion_;
    Swapchain::Overlay lastOverlay_;  // the widgets as last drawn, over progressive pictures
    io::RgbaImage picture_;
    job::FrameReport lastFrame_;
    bool lastFrameMoving_ = false;  // lastFrame_ was drawn at low quality while the camera moved
    std::unique_ptr<UiOverlay> ui_;  // after the swapchain: gone before it
    ControlPanel panel_;
    std::optional<PanelChoices> choices_;
    std::vector<ScriptEvent> script_;
    bool fitRange_;               // the transfer range follows the data (time step, field)
    scene::Scene shownOptics_;    // the optics the renderers draw (copyOptics)
    size_t next_ = 0;             // the next scripted event
    uint32_t framesToWait_ = 0;   // wait_frames: frames still to show
    std::filesystem::path screenshotPath_;  // a scripted screenshot's
    double cursorX_ = 0.0, cursorY_ = 0.0;
    struct Press {
        MouseButton button;
        glm::vec2 at;  // where it went down
        bool shift, ctrl;
    };
    std::optional<Press> press_;  // a button held down
    bool rebuildDue_ = true, cameraDue_ = false, opticsDue_ = false, renderDue_ = false, presentDue_ = false, screenshotDue_ = false;
    uint32_t screenshots_ = 0;
    // Last: the worker ends (the future's destructor waits) before anything it uses goes.
    struct Loaded {
        std::unique_ptr<job::Renderer> renderer;
        scene::Scene scene;
    };
    std::future<Loaded> loading_;
    std::chrono::steady_clock::time_point loadStart_;
    uint32_t progressFrames_ = 0;  // pictures shown while the renderer was built
};

}  // namespace

uint32_t runViewer(scene::Scene scene, const ViewerOptions& options) {
    Viewer viewer(std::move(scene), options);
    return viewer.run();
}

}  // namespace facetray::viewer
