// The viewer's widgets (Dear ImGui): time step slider, field selector, transfer-function
// editor (scalar range, opacity scale, opacity control points), sampling, composite and
// boundary modes; and the GPU time of every frame-graph pass of the last frame.
#pragma once

#include <string>
#include <vector>

#include "job/renderer.h"
#include "scene/scene.h"

namespace facetray::viewer {

// What the panel offers to choose from (empty where the data has none).
struct PanelChoices {
    std::vector<std::string> timeSteps;
    std::vector<std::string> fields;
};

// A window with the step a renderer is being built in and the time it has taken so far.
void drawProgress(const std::string& step, double seconds);

class ControlPanel {
public:
    // Draws the widgets between UiOverlay::beginFrame and endFrame. Returns true when the
    // scene changed in a way that needs a new renderer (applied once a widget is let go).
    bool draw(scene::Scene& scene, const PanelChoices& choices, const job::FrameReport& lastFrame);

private:
    bool drawTransferFunction(scene::Scene& scene);
    bool drawModes(scene::Scene& scene);

    std::vector<scene::OpacityPoint> unscaledOpacity_;  // the opacity points before the scale
    float opacityScale_ = 1.0f;
};

}  // namespace facetray::viewer
