#include "viewer/view_brush.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace facetray::viewer {

namespace {

// A drag closer than this to a parallel-coordinates axis brushes it.
constexpr float kAxisReachPixels = 12.0f;

struct Frame {
    float margin, width, height;  // plot width and height in pixels
    float x(float pixel) const { return std::clamp((pixel - margin) / width, 0.0f, 1.0f); }
    float y(float pixel) const { return std::clamp(1.0f - (pixel - margin) / height, 0.0f, 1.0f); }
};

std::pair<float, float> axisRange(const scene::LinePlotSpec& spec, size_t axis, size_t view) {
    if (!spec.ranges[axis])
        throw std::runtime_error("views[" + std::to_string(view) + "]: axis '" + spec.axes[axis] +
                                 "' has no range in the scene; give it one ({\"column\", \"range\"}) to brush it");
    return *spec.ranges[axis];
}

// The interval of plot coordinates [a, b] (either order) on `axis`.
doi::RangeBrush interval(const scene::LinePlotSpec& spec, size_t axis, size_t view, float a, float b) {
    const auto [lo, hi] = axisRange(spec, axis, view);
    doi::RangeBrush brush;
    brush.innerLo = brush.outerLo = lo + std::min(a, b) * (hi - lo);
    brush.innerHi = brush.outerHi = lo + std::max(a, b) * (hi - lo);
    return brush;
}

// The criterion of the view on `field`: replaced where it owns one, else added to its feature.
void setCriterion(scene::Scene& scene, scene::LinePlotSpec& spec, const std::string& field, const doi::RangeBrush& brush) {
    doi::FeatureSet& tree = scene.doi;
    if (!spec.viewCriterion) {
        tree.features.emplace_back();
        spec.viewCriterion = doi::ViewCriterion{uint32_t(tree.features.size() - 1), {}};
    }
    doi::ViewCriterion& owned = *spec.viewCriterion;
    std::vector<doi::Criterion>& criteria = tree.features.at(owned.feature).criteria;
    std::vector<uint32_t> ownedIndices = owned.criteria;
    if (ownedIndices.empty())
        for (uint32_t c = 0; c < criteria.size(); ++c) ownedIndices.push_back(c);
    for (uint32_t c : ownedIndices)
        if (criteria[c].field == field && criteria[c].time.empty() && !criteria[c].similarity) {
            criteria[c].brush = brush;
            return;
        }
    const bool ownsAll = owned.criteria.empty();
    criteria.push_back({field, "", brush});
    // A view that owned all of its feature's criteria still does; otherwise it lists the new one.
    if (!ownsAll) owned.criteria.push_back(uint32_t(criteria.size() - 1));
}

std::string describe(size_t view, const std::string& field, const doi::RangeBrush& brush, uint32_t feature) {
    std::ostringstream text;
    text.precision(9);
    text << "views[" << view << "]: " << field << " in [" << brush.innerLo << ", " << brush.innerHi << "] (feature "
         << feature << ")";
    return text.str();
}

}  // namespace

std::optional<AppliedBrush> applyViewBrush(scene::Scene& scene, size_t view, glm::vec2 from, glm::vec2 to) {
    if (view >= scene.views.size() || !scene.views[view]) return std::nullopt;
    scene::LinePlotSpec& spec = *scene.views[view];
    const Frame frame{spec.margin, float(scene.render.width) - 2.0f * spec.margin,
                      float(scene.render.height) - 2.0f * spec.margin};
    if (frame.width <= 0.0f || frame.height <= 0.0f) return std::nullopt;
    AppliedBrush applied;
    auto brushAxis = [&](size_t axis, const doi::RangeBrush& brush) {
        if (!(brush.innerHi > brush.innerLo)) return false;
        setCriterion(scene, spec, spec.axes[axis], brush);
        if (!applied.description.empty()) applied.description += "; ";
        applied.description += describe(view, spec.axes[axis], brush, spec.viewCriterion->feature);
        return true;
    };
    if (spec.view == "parallel_coordinates") {
        const size_t axes = spec.axes.size();
        const float t = frame.x(from.x) * float(axes - 1);
        const size_t axis = size_t(std::lround(t));
        if (std::abs(t - float(axis)) * frame.width / float(axes - 1) > kAxisReachPixels) return std::nullopt;
        if (!brushAxis(axis, interval(spec, axis, view, frame.y(from.y), frame.y(to.y)))) return std::nullopt;
    } else if (spec.view == "scatterplot") {
        const bool x = brushAxis(0, interval(spec, 0, view, frame.x(from.x), frame.x(to.x)));
        const bool y = brushAxis(1, interval(spec, 1, view, frame.y(from.y), frame.y(to.y)));
        if (!x && !y) return std::nullopt;
    } else if (spec.view == "histogram") {
        if (!brushAxis(0, interval(spec, 0, view, frame.x(from.x), frame.x(to.x)))) return std::nullopt;
    } else {
        return std::nullopt;  // time series and phase space: not brushed with the mouse yet
    }
    return applied;
}

}  // namespace facetray::viewer
