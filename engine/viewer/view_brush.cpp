#include "viewer/view_brush.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace facetray::viewer {

namespace {

// A drag or click closer than this to a parallel-coordinates axis or a time step reaches it.
constexpr float kAxisReachPixels = 12.0f;

struct Frame {
    float margin, width, height;  // plot width and height in pixels
    float x(float pixel) const { return std::clamp((pixel - margin) / width, 0.0f, 1.0f); }
    float y(float pixel) const { return std::clamp(1.0f - (pixel - margin) / height, 0.0f, 1.0f); }
};

Frame plotFrame(const scene::Scene& scene, const scene::LinePlotSpec& spec) {
    return {spec.margin, float(scene.render.width) - 2.0f * spec.margin, float(scene.render.height) - 2.0f * spec.margin};
}

std::string viewName(size_t view) { return "views[" + std::to_string(view) + "]"; }

// The parallel-coordinates axis within reach of pixel column x.
std::optional<size_t> axisNear(const scene::LinePlotSpec& spec, const Frame& frame, float x) {
    const size_t axes = spec.axes.size();
    if (axes < 2) return std::nullopt;
    const float t = frame.x(x) * float(axes - 1);
    const size_t axis = size_t(std::lround(t));
    if (std::abs(t - float(axis)) * frame.width / float(axes - 1) > kAxisReachPixels) return std::nullopt;
    return axis;
}

// One interval a drag draws: plot coordinates [a, b] (either order) on axis `axis`, at time
// step `time` (empty: the rendered one).
struct Stroke {
    size_t axis;
    std::string time;
    float a, b;
};

// The time steps (indices) a time series' rectangle over pixel columns [x0, x1] covers.
std::vector<size_t> coveredSteps(const Frame& frame, size_t steps, float x0, float x1) {
    const float lo = std::min(x0, x1), hi = std::max(x0, x1);
    auto column = [&](size_t s) { return frame.margin + float(s) / float(steps - 1) * frame.width; };
    std::vector<size_t> covered;
    for (size_t s = 0; s < steps; ++s)
        if (column(s) >= lo && column(s) <= hi) covered.push_back(s);
    if (!covered.empty()) return covered;
    size_t nearest = 0;
    auto distance = [&](size_t s) { return std::max({lo - column(s), column(s) - hi, 0.0f}); };
    for (size_t s = 1; s < steps; ++s)
        if (distance(s) < distance(nearest)) nearest = s;
    if (distance(nearest) <= kAxisReachPixels) covered.push_back(nearest);
    return covered;
}

// The intervals a drag from `from` to `to` draws in the view.
std::vector<Stroke> strokes(const scene::LinePlotSpec& spec, const Frame& frame, size_t view, glm::vec2 from, glm::vec2 to,
                            const std::vector<std::string>& timeSteps) {
    if (spec.view == "parallel_coordinates") {
        const std::optional<size_t> axis = axisNear(spec, frame, from.x);
        if (!axis) return {};
        return {{*axis, "", frame.y(from.y), frame.y(to.y)}};
    }
    if (spec.view == "scatterplot" || spec.view == "phase_space") {
        if (spec.axes.size() != 2) return {};
        return {{0, "", frame.x(from.x), frame.x(to.x)}, {1, "", frame.y(from.y), frame.y(to.y)}};
    }
    if (spec.view == "histogram") return {{0, "", frame.x(from.x), frame.x(to.x)}};
    // A time series: the value range at every time step the rectangle covers.
    if (timeSteps.size() < 2)
        throw std::runtime_error(viewName(view) + ": brushing a time series needs the names of the data's time steps "
                                 "(a mesh's; a table has none)");
    std::vector<Stroke> drawn;
    for (size_t s : coveredSteps(frame, timeSteps.size(), from.x, to.x))
        drawn.push_back({0, timeSteps[s], frame.y(from.y), frame.y(to.y)});
    return drawn;
}

std::pair<float, float> axisRange(const scene::LinePlotSpec& spec, size_t axis, size_t view) {
    if (!spec.ranges[axis])
        throw std::runtime_error(viewName(view) + ": axis '" + spec.axes[axis] +
                                 "' has no range in the scene; give it one ({\"column\", \"range\"}) to brush it");
    return *spec.ranges[axis];
}

// The values [lo, hi] of a stroke's plot coordinates.
std::pair<float, float> strokeValues(const scene::LinePlotSpec& spec, const Stroke& stroke, size_t view) {
    const auto [lo, hi] = axisRange(spec, stroke.axis, view);
    return {lo + std::min(stroke.a, stroke.b) * (hi - lo), lo + std::max(stroke.a, stroke.b) * (hi - lo)};
}

// The indices of the criteria the view owns within its feature.
std::vector<uint32_t> ownedIndices(const doi::FeatureSet& tree, const doi::ViewCriterion& owned) {
    if (!owned.criteria.empty()) return owned.criteria;
    std::vector<uint32_t> all(tree.features.at(owned.feature).criteria.size());
    for (uint32_t c = 0; c < all.size(); ++c) all[c] = c;
    return all;
}

// The view's range criterion on `field` at `time`, if it owns one.
doi::Criterion* ownedCriterion(scene::Scene& scene, const scene::LinePlotSpec& spec, const std::string& field,
                               const std::string& time) {
    if (!spec.viewCriterion) return nullptr;
    std::vector<doi::Criterion>& criteria = scene.doi.features.at(spec.viewCriterion->feature).criteria;
    for (uint32_t c : ownedIndices(scene.doi, *spec.viewCriterion))
        if (criteria[c].field == field && criteria[c].time == time && !criteria[c].similarity) return &criteria[c];
    return nullptr;
}

// The criterion of the view on `field` at `time`: replaced where it owns one, else added to its feature.
void setCriterion(scene::Scene& scene, scene::LinePlotSpec& spec, const std::string& field, const std::string& time,
                  const doi::RangeBrush& brush) {
    if (doi::Criterion* owned = ownedCriterion(scene, spec, field, time)) {
        owned->brush = brush;
        return;
    }
    doi::FeatureSet& tree = scene.doi;
    if (!spec.viewCriterion) {
        tree.features.emplace_back();
        spec.viewCriterion = doi::ViewCriterion{uint32_t(tree.features.size() - 1), {}};
    }
    doi::ViewCriterion& owned = *spec.viewCriterion;
    std::vector<doi::Criterion>& criteria = tree.features.at(owned.feature).criteria;
    criteria.push_back({field, time, brush});
    // A view that owned all of its feature's criteria still does; otherwise it lists the new one.
    if (!owned.criteria.empty()) owned.criteria.push_back(uint32_t(criteria.size() - 1));
}

std::string describe(size_t view, const doi::Criterion& c, uint32_t feature) {
    std::ostringstream text;
    text.precision(9);
    text << viewName(view) << ": " << c.field;
    if (!c.time.empty()) text << " at time " << c.time;
    text << " in [" << c.brush.innerLo << ", " << c.brush.innerHi << "]";
    if (c.brush.outerLo != c.brush.innerLo || c.brush.outerHi != c.brush.innerHi)
        text << " outer [" << c.brush.outerLo << ", " << c.brush.outerHi << "]";
    text << " (feature " << feature << ")";
    return text.str();
}

void append(AppliedBrush& applied, const std::string& text) {
    if (!applied.description.empty()) applied.description += "; ";
    applied.description += text;
}

// Every line view of the scene, the single `lines` plot included.
void forEachView(scene::Scene& scene, const std::function<void(scene::LinePlotSpec&)>& visit) {
    if (scene.lines) visit(*scene.lines);
    for (std::optional<scene::LinePlotSpec>& view : scene.views)
        if (view) visit(*view);
}

// Criterion `index` of feature `feature` leaves the tree; the views' lists follow. A view that
// listed only that criterion owns nothing of the feature any more (an empty list would mean all
// of it), so it loses its view criterion.
void eraseCriterion(scene::Scene& scene, uint32_t feature, uint32_t index) {
    std::vector<doi::Criterion>& criteria = scene.doi.features[feature].criteria;
    criteria.erase(criteria.begin() + index);
    forEachView(scene, [&](scene::LinePlotSpec& spec) {
        if (!spec.viewCriterion || spec.viewCriterion->feature != feature || spec.viewCriterion->criteria.empty()) return;
        std::vector<uint32_t>& list = spec.viewCriterion->criteria;
        list.erase(std::remove(list.begin(), list.end(), index), list.end());
        for (uint32_t& c : list)
            if (c > index) --c;
        if (list.empty()) spec.viewCriterion.reset();
    });
}

// A feature without criteria leaves the tree (a feature must have one); the views that own
// criteria of it lose their view criterion, those of later features are renumbered.
void eraseFeature(scene::Scene& scene, uint32_t feature) {
    scene.doi.features.erase(scene.doi.features.begin() + feature);
    forEachView(scene, [&](scene::LinePlotSpec& spec) {
        if (!spec.viewCriterion) return;
        if (spec.viewCriterion->feature == feature) spec.viewCriterion.reset();
        else if (spec.viewCriterion->feature > feature) --spec.viewCriterion->feature;
    });
}

}  // namespace

std::optional<AppliedBrush> applyViewBrush(scene::Scene& scene, size_t view, glm::vec2 from, glm::vec2 to,
                                           BrushInterval interval, const std::vector<std::string>& timeSteps) {
    if (view >= scene.views.size() || !scene.views[view]) return std::nullopt;
    scene::LinePlotSpec& spec = *scene.views[view];
    const Frame frame = plotFrame(scene, spec);
    if (frame.width <= 0.0f || frame.height <= 0.0f) return std::nullopt;
    AppliedBrush applied;
    for (const Stroke& stroke : strokes(spec, frame, view, from, to, timeSteps)) {
        const auto [lo, hi] = strokeValues(spec, stroke, view);
        if (!(hi > lo)) continue;  // a drag along one direction only leaves the other axis alone
        const std::string& field = spec.axes[stroke.axis];
        if (interval == BrushInterval::Inner) {
            setCriterion(scene, spec, field, stroke.time, {lo, hi, lo, hi, false});
        } else {
            doi::Criterion* owned = ownedCriterion(scene, spec, field, stroke.time);
            if (!owned) continue;  // nothing to widen
            owned->brush.outerLo = std::min(lo, owned->brush.innerLo);
            owned->brush.outerHi = std::max(hi, owned->brush.innerHi);
        }
        append(applied, describe(view, *ownedCriterion(scene, spec, field, stroke.time), spec.viewCriterion->feature));
    }
    if (applied.description.empty()) return std::nullopt;
    return applied;
}

std::optional<AppliedBrush> removeViewBrush(scene::Scene& scene, size_t view, glm::vec2 at) {
    if (view >= scene.views.size() || !scene.views[view]) return std::nullopt;
    scene::LinePlotSpec& spec = *scene.views[view];
    if (!spec.viewCriterion) return std::nullopt;
    std::vector<std::string> fields = spec.axes;
    if (spec.view == "parallel_coordinates") {
        const std::optional<size_t> axis = axisNear(spec, plotFrame(scene, spec), at.x);
        if (!axis) return std::nullopt;
        fields = {spec.axes[*axis]};
    }
    const uint32_t feature = spec.viewCriterion->feature;
    std::vector<uint32_t> doomed;
    for (uint32_t c : ownedIndices(scene.doi, *spec.viewCriterion)) {
        const std::string& field = scene.doi.features[feature].criteria[c].field;
        if (std::find(fields.begin(), fields.end(), field) != fields.end()) doomed.push_back(c);
    }
    if (doomed.empty()) return std::nullopt;
    AppliedBrush removed;
    std::sort(doomed.rbegin(), doomed.rend());  // from the back: the indices still to go stay valid
    for (uint32_t c : doomed) {
        append(removed, describe(view, scene.doi.features[feature].criteria[c], feature));
        eraseCriterion(scene, feature, c);
    }
    if (scene.doi.features[feature].criteria.empty()) {
        eraseFeature(scene, feature);
        append(removed, "feature " + std::to_string(feature) + " left the tree");
    }
    return removed;
}

}  // namespace facetray::viewer
