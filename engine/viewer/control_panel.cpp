#include "viewer/control_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace facetray::viewer {

namespace {

// A combo box over `names`; true when another entry was picked.
template <typename Enum>
bool comboOf(const char* label, Enum& value, const std::vector<const char*>& names) {
    int index = int(value);
    if (!ImGui::Combo(label, &index, names.data(), int(names.size()))) return false;
    value = Enum(index);
    return true;
}

// Passes of one name (one per brick and layer) summed: the time each kind of work took.
void drawTimings(const job::FrameReport& frame) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x - 10.0f, display.y - 10.0f), ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.6f);
    ImGui::Begin("GPU passes", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("frame %.1f ms (host clock)", frame.frameMs);
    std::map<std::string, std::pair<double, int>> byName;
    for (const graph::PassTiming& pass : frame.passes) {
        auto& [ms, count] = byName[pass.name];
        ms += pass.gpuMs;
        ++count;
    }
    for (const auto& [name, total] : byName) ImGui::Text("%-22s %7.2f ms  x%d", name.c_str(), total.first, total.second);
    ImGui::End();
}

}  // namespace

void drawProgress(const std::string& step, double seconds) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(size.x - 20.0f, 420.0f), 0.0f), ImGuiCond_Always);
    ImGui::Begin("loading", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs);
    ImGui::TextWrapped("%s", step.empty() ? "preparing" : step.c_str());
    // The steps do not know their length: the bar runs round once a second.
    char elapsed[32];
    std::snprintf(elapsed, sizeof elapsed, "%.1f s", seconds);
    ImGui::ProgressBar(float(seconds - std::floor(seconds)), ImVec2(-1.0f, 0.0f), elapsed);
    ImGui::End();
}

bool ControlPanel::draw(scene::Scene& scene, const PanelChoices& choices, const job::FrameReport& lastFrame) {
    bool changed = false;
    ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(260.0f, 0.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.6f);
    ImGui::Begin("facetray");
    ImGui::PushItemWidth(-90.0f);  // room for the labels
    if (choices.timeSteps.size() > 1) {
        // A scene without a time step shows the last one (job::loadSceneField).
        auto current = std::find(choices.timeSteps.begin(), choices.timeSteps.end(), scene.data.time);
        int index = current == choices.timeSteps.end() ? int(choices.timeSteps.size()) - 1
                                                       : int(current - choices.timeSteps.begin());
        ImGui::SliderInt("time step", &index, 0, int(choices.timeSteps.size()) - 1,
                         choices.timeSteps[size_t(index)].c_str());
        if (ImGui::IsItemDeactivatedAfterEdit()) {
            scene.data.time = choices.timeSteps[size_t(index)];
            changed = true;
        }
    }
    if (!choices.fields.empty() && ImGui::BeginCombo("field", scene.data.field.empty() ? choices.fields.front().c_str()
                                                                                         : scene.data.field.c_str())) {
        for (const std::string& name : choices.fields)
            if (ImGui::Selectable(name.c_str(), name == scene.data.field) && name != scene.data.field) {
                scene.data.field = name;
                scene.transferRangeGiven = false;  // the new field's range
                unscaledOpacity_.clear();
                changed = true;
            }
        ImGui::EndCombo();
    }
    changed |= drawTransferFunction(scene);
    changed |= drawModes(scene);
    ImGui::PopItemWidth();
    ImGui::End();
    drawTimings(lastFrame);
    return changed;
}

bool ControlPanel::drawTransferFunction(scene::Scene& scene) {
    if (!ImGui::CollapsingHeader("transfer function", ImGuiTreeNodeFlags_DefaultOpen)) return false;
    scene::TransferFunction& transfer = scene.transfer;
    if (unscaledOpacity_.size() != transfer.opacity.size()) {
        unscaledOpacity_ = transfer.opacity;
        opacityScale_ = 1.0f;
    }
    bool changed = false;
    const float width = std::max(transfer.s_max - transfer.s_min, 1e-6f);
    float range[2] = {transfer.s_min, transfer.s_max};
    ImGui::DragFloat2("range", range, width / 200.0f, 0.0f, 0.0f, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit() && range[1] > range[0]) {
        transfer.s_min = range[0];
        transfer.s_max = range[1];
        changed = true;
    }
    ImGui::SliderFloat("alpha scale", &opacityScale_, 0.05f, 4.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    const bool scaled = ImGui::IsItemDeactivatedAfterEdit();
    // The control points' opacities (before the scale), at their positions in the window.
    for (size_t i = 0; i < unscaledOpacity_.size(); ++i) {
        ImGui::PushID(int(i));
        char label[32];
        std::snprintf(label, sizeof label, "alpha @%.2f", unscaledOpacity_[i].x);
        ImGui::SliderFloat(label, &unscaledOpacity_[i].alpha, 0.0f, 1.0f, "%.3f");
        changed |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::PopID();
    }
    if (scaled || changed) {
        for (size_t i = 0; i < unscaledOpacity_.size(); ++i)
            transfer.opacity[i].alpha = std::min(1.0f, unscaledOpacity_[i].alpha * opacityScale_);
        changed = true;
    }
    return changed;
}

bool ControlPanel::drawModes(scene::Scene& scene) {
    if (!ImGui::CollapsingHeader("render", ImGuiTreeNodeFlags_DefaultOpen)) return false;
    bool changed = comboOf("sampling", scene.render.sampling, {"constant", "linear", "mean value", "adaptive"});
    changed |= comboOf("composite", scene.render.mode, {"emission-absorption", "iso-surface", "maximum intensity"});
    changed |= comboOf("boundary", scene.render.boundary.style,
                       {"none", "silhouette", "shaded", "shaded back, silhouette front"});
    return changed;
}

}  // namespace facetray::viewer
