// The viewer's widgets (Dear ImGui): time step slider, field selector, transfer-function
// editor (scalar range, colour and opacity control points: position, value, add, remove; the
// focus opacity), sampling, composite and boundary modes; and the GPU time of every
// frame-graph pass of the last frame.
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

// What a panel frame changed in the scene.
struct PanelEdit {
    bool data = false;    // time step, field or sampling: a new renderer
    bool optics = false;  // only the transfer function or the optical model: Renderer::setOptics
    bool time = false;    // the time step (its range is refitted unless the user set one)
    bool range = false;   // the user set the scalar range
    bool field = false;   // another field (its own range)
};

class ControlPanel {
public:
    // Draws the widgets between UiOverlay::beginFrame and endFrame. A change is written into the
    // scene once no widget is held (a drag or a colour picker let go).
    // lastFrameAtSceneQuality: the frame was not one of the low-quality ones drawn while the
    // camera moves (its depth layer warning would then be the moving frames' one layer's).
    PanelEdit draw(scene::Scene& scene, const PanelChoices& choices, const job::FrameReport& lastFrame,
                   bool lastFrameAtSceneQuality);

private:
    void drawTransferFunction(const scene::Scene& scene);
    static void drawBindings();
    void drawModes(scene::Scene& scene, PanelEdit& edit);
    // Writes editing_ into the scene once no widget is held.
    void applyTransferFunction(scene::Scene& scene, PanelEdit& edit);

    // The transfer function being edited: the scene's, with the changes of widgets still held.
    scene::TransferFunction editing_;
    float focusOpacity_ = 1.0f;
    bool pending_ = false;       // editing_ differs from the scene's
    bool rangePending_ = false;  // ... in its range
};

}  // namespace facetray::viewer
