// `facetray view`: a scene in a window. Left drag orbits, middle or shift + left drag pans,
// the wheel zooms; in an attribute view a left drag brushes, Ctrl + left drag sets the brush's
// outer interval (a smooth brush) and a right click removes the brush under the cursor
// (view_brush.h); [ and ] step to the previous and next time step; P or F12 saves a
// screenshot; Q or Escape closes. Widgets change the time step, field, transfer function and
// modes. A camera change moves the renderer (Renderer::setCamera), a new transfer function,
// composite or boundary mode is applied to it (Renderer::setOptics); other changes make a new one.
#pragma once

#include <cstdint>
#include <filesystem>

#include "scene/scene.h"

namespace facetray::viewer {

struct ViewerOptions {
    // Where screenshots go; empty: facetray-screenshot-<n>.png in the working directory.
    std::filesystem::path screenshot;
    // When > 0: show this many frames, save the last one shown to `screenshot`, and exit.
    uint32_t frames = 0;
    // When set: replay these events (event_script.h), then exit.
    std::filesystem::path script;
    // The widgets (Dear ImGui) over the picture; without them the window shows exactly what
    // `facetray render` writes.
    bool widgets = true;
};

// Runs until the window is closed (or the frames are shown). Returns the number of
// validation messages the Vulkan context saw (0 when validation is off).
uint32_t runViewer(scene::Scene scene, const ViewerOptions& options);

}  // namespace facetray::viewer
