#include "viewer/transfer_edits.h"

#include <algorithm>
#include <cmath>

namespace facetray::viewer {

namespace {

float clamp01(float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; }

// Where the new point goes: the middle of the widest of the gaps [0, x0], [x_i, x_i+1], [x_n, 1].
template <typename Point>
float widestGapMiddle(const std::vector<Point>& points) {
    float bestLo = 0.0f, bestHi = points.empty() ? 1.0f : points.front().x;
    auto consider = [&](float lo, float hi) {
        if (hi - lo > bestHi - bestLo) bestLo = lo, bestHi = hi;
    };
    for (size_t i = 1; i < points.size(); ++i) consider(points[i - 1].x, points[i].x);
    if (!points.empty()) consider(points.back().x, 1.0f);
    return 0.5f * (bestLo + bestHi);
}

template <typename Point, typename Value>
size_t insertAt(std::vector<Point>& points, float x, Value value) {
    const auto at = std::upper_bound(points.begin(), points.end(), x, [](float v, const Point& p) { return v < p.x; });
    const size_t index = size_t(at - points.begin());
    points.insert(at, Point{x, value});
    return index;
}

// What the points give at x, by the transfer function's own interpolation (an empty list: white,
// opacity 0).
glm::vec4 valueAt(const std::vector<scene::ColorPoint>& colors, const std::vector<scene::OpacityPoint>& opacity, float x) {
    scene::TransferFunction function;
    function.colors = colors.empty() ? std::vector<scene::ColorPoint>{{0.0f, glm::vec3(1.0f)}} : colors;
    function.opacity = opacity.empty() ? std::vector<scene::OpacityPoint>{{0.0f, 0.0f}} : opacity;
    return function.evaluate(x);
}

}  // namespace

size_t addPoint(std::vector<scene::ColorPoint>& points) {
    const float x = widestGapMiddle(points);
    return insertAt(points, x, glm::vec3(valueAt(points, {}, x)));
}

size_t addPoint(std::vector<scene::OpacityPoint>& points) {
    const float x = widestGapMiddle(points);
    return insertAt(points, x, valueAt({}, points, x).a);
}

template <typename Point>
bool movePoint(std::vector<Point>& points, size_t index, float x) {
    if (index >= points.size() || !std::isfinite(x)) return false;
    const float lo = index > 0 ? points[index - 1].x + kMinPointGap : 0.0f;
    const float hi = index + 1 < points.size() ? points[index + 1].x - kMinPointGap : 1.0f;
    if (lo > hi) return false;
    points[index].x = std::clamp(x, lo, hi);
    return true;
}

template bool movePoint(std::vector<scene::ColorPoint>&, size_t, float);
template bool movePoint(std::vector<scene::OpacityPoint>&, size_t, float);

void setColor(scene::ColorPoint& point, const float rgb[3]) {
    point.rgb = glm::vec3(clamp01(rgb[0]), clamp01(rgb[1]), clamp01(rgb[2]));
}

void setOpacity(scene::OpacityPoint& point, float alpha) { point.alpha = clamp01(alpha); }

bool setRange(scene::TransferFunction& transfer, float lo, float hi) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) return false;
    transfer.s_min = lo;
    transfer.s_max = hi;
    return true;
}

}  // namespace facetray::viewer
