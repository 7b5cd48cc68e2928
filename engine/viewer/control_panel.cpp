#include "viewer/control_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "viewer/transfer_edits.h"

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

// Passes of one name (one per brick and layer) summed: the time each kind of work took; and
// the warning of a frame whose depth layers cut rays short (job::depthLayerWarning).
void drawTimings(const job::FrameReport& frame, const std::string& warning) {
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
    if (!warning.empty()) {
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", warning.c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

// The transfer function over the window as the renderer sees it: a colour bar, with the
// opacity (times the focus opacity) as a curve over it.
void drawTransferPreview(const scene::TransferFunction& transfer, float focusOpacity) {
    constexpr int kSegments = 64;
    const float width = std::max(ImGui::CalcItemWidth(), 60.0f), height = 36.0f;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    glm::vec4 left = transfer.evaluate(0.0f);
    ImVec2 lastCurve(origin.x, origin.y + height * (1.0f - left.a * focusOpacity));
    for (int i = 1; i <= kSegments; ++i) {
        const float x = float(i) / kSegments;
        const glm::vec4 right = transfer.evaluate(x);
        const ImU32 a = ImGui::ColorConvertFloat4ToU32(ImVec4(left.r, left.g, left.b, 1.0f));
        const ImU32 b = ImGui::ColorConvertFloat4ToU32(ImVec4(right.r, right.g, right.b, 1.0f));
        const float x0 = origin.x + width * float(i - 1) / kSegments, x1 = origin.x + width * x;
        draw->AddRectFilledMultiColor(ImVec2(x0, origin.y), ImVec2(x1, origin.y + height), a, b, b, a);
        const ImVec2 curve(x1, origin.y + height * (1.0f - right.a * focusOpacity));
        draw->AddLine(lastCurve, curve, IM_COL32(255, 255, 255, 255), 2.0f);
        lastCurve = curve;
        left = right;
    }
    ImGui::Dummy(ImVec2(width, height));
}

// A point's position in the window, shown with the scalar it stands for; true when it moved.
template <typename Point>
bool drawPosition(std::vector<Point>& points, size_t index, const scene::TransferFunction& transfer) {
    float x = points[index].x;
    char format[48];
    std::snprintf(format, sizeof format, "%%.3f (%.4g)", transfer.s_min + x * (transfer.s_max - transfer.s_min));
    ImGui::SetNextItemWidth(-40.0f);
    return ImGui::DragFloat("##x", &x, 0.002f, 0.0f, 1.0f, format) && movePoint(points, index, x);
}

// One list of control points, a row each: its value (drawValue), its position, a button that
// removes it; and a button that adds one. True when the list changed.
template <typename Point, typename DrawValue>
bool drawPoints(const char* title, std::vector<Point>& points, const scene::TransferFunction& transfer, DrawValue drawValue) {
    ImGui::PushID(title);
    ImGui::TextUnformatted(title);
    bool changed = false;
    std::optional<size_t> removed;
    for (size_t i = 0; i < points.size(); ++i) {
        ImGui::PushID(int(i));
        changed |= drawValue(points[i]);
        ImGui::SameLine();
        changed |= drawPosition(points, i, transfer);
        ImGui::SameLine();
        if (ImGui::SmallButton("-")) removed = i;
        ImGui::PopID();
    }
    if (removed) changed |= removePoint(points, *removed);
    if (ImGui::SmallButton("add")) {
        addPoint(points);
        changed = true;
    }
    ImGui::PopID();
    return changed;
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

PanelEdit ControlPanel::draw(scene::Scene& scene, const PanelChoices& choices, const job::FrameReport& lastFrame,
                             bool lastFrameAtSceneQuality) {
    PanelEdit edit;
    ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(300.0f, 0.0f), ImGuiCond_FirstUseEver);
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
            edit.data = edit.time = true;
        }
    }
    if (!choices.fields.empty() && ImGui::BeginCombo("field", scene.data.field.empty() ? choices.fields.front().c_str()
                                                                                         : scene.data.field.c_str())) {
        for (const std::string& name : choices.fields)
            if (ImGui::Selectable(name.c_str(), name == scene.data.field) && name != scene.data.field) {
                scene.data.field = name;
                scene.transferRangeGiven = false;  // the new field's range
                edit.data = edit.field = true;
            }
        ImGui::EndCombo();
    }
    drawTransferFunction(scene);
    drawModes(scene, edit);
    applyTransferFunction(scene, edit);
    drawBindings();
    ImGui::PopItemWidth();
    ImGui::End();
    drawTimings(lastFrame, lastFrameAtSceneQuality ? job::depthLayerWarning(lastFrame, scene) : std::string());
    return edit;
}

void ControlPanel::drawTransferFunction(const scene::Scene& scene) {
    // Between edits the editor follows the scene (a new field's range, a refit time step).
    if (!pending_) {
        editing_ = scene.transfer;
        focusOpacity_ = scene.render.focus_opacity;
    }
    if (ImGui::CollapsingHeader("transfer function", ImGuiTreeNodeFlags_DefaultOpen)) {
        drawTransferPreview(editing_, focusOpacity_);
        const float width = std::max(editing_.s_max - editing_.s_min, 1e-6f);
        float range[2] = {editing_.s_min, editing_.s_max};
        if (ImGui::DragFloat2("range", range, width / 200.0f, 0.0f, 0.0f, "%.4g") &&
            setRange(editing_, range[0], range[1]))
            pending_ = rangePending_ = true;
        if (ImGui::SliderFloat("focus opacity", &focusOpacity_, 0.0f, 1.0f, "%.3f")) {
            focusOpacity_ = std::clamp(focusOpacity_, 0.0f, 1.0f);
            pending_ = true;
        }
        pending_ |= drawPoints("colours", editing_.colors, editing_, [](scene::ColorPoint& point) {
            float rgb[3] = {point.rgb.r, point.rgb.g, point.rgb.b};
            if (!ImGui::ColorEdit3("##value", rgb, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_Float)) return false;
            setColor(point, rgb);
            return true;
        });
        pending_ |= drawPoints("opacities", editing_.opacity, editing_, [](scene::OpacityPoint& point) {
            float alpha = point.alpha;
            ImGui::SetNextItemWidth(70.0f);
            if (!ImGui::SliderFloat("##value", &alpha, 0.0f, 1.0f, "%.3f")) return false;
            setOpacity(point, alpha);
            return true;
        });
    }
}

void ControlPanel::applyTransferFunction(scene::Scene& scene, PanelEdit& edit) {
    // Once the widget is let go: a drag applies once, not every frame.
    if (!pending_ || ImGui::IsAnyItemActive()) return;
    scene.transfer = editing_;
    scene.render.focus_opacity = focusOpacity_;
    edit.optics = true;
    edit.range = rangePending_;
    pending_ = rangePending_ = false;
}

// What the mouse and keys do (docs/viewer.md), folded away until asked for.
void ControlPanel::drawBindings() {
    if (!ImGui::CollapsingHeader("mouse and keys")) return;
    ImGui::TextUnformatted("3D view: left drag orbits, middle or shift + left drag pans,\n"
                           "wheel zooms.\n"
                           "Attribute views: left drag brushes, Ctrl + left drag sets the\n"
                           "outer interval (a smooth brush), right click removes the brush\n"
                           "under the cursor.\n"
                           "Keys: [ and ] step in time, P or F12 saves a screenshot,\n"
                           "Q or Escape closes.");
}

void ControlPanel::drawModes(scene::Scene& scene, PanelEdit& edit) {
    if (!ImGui::CollapsingHeader("render", ImGuiTreeNodeFlags_DefaultOpen)) return;
    edit.data |= comboOf("sampling", scene.render.sampling, {"constant", "linear", "mean value", "adaptive"});
    // The optical model: the renderer takes it as it takes the transfer function (setOptics).
    edit.optics |= comboOf("composite", scene.render.mode, {"emission-absorption", "iso-surface", "maximum intensity"});
    edit.optics |= comboOf("boundary", scene.render.boundary.style,
                           {"none", "silhouette", "shaded", "shaded back, silhouette front"});
}

}  // namespace facetray::viewer
