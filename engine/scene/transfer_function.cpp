#include "scene/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace facetray::scene {
namespace {

bool inUnitInterval(float v) { return std::isfinite(v) && v >= 0.0f && v <= 1.0f; }

template <typename Point>
void validateAbscissae(const std::vector<Point>& points, const char* list_name) {
    if (points.empty())
        throw TransferFunctionError(std::string("transfer function ") + list_name +
                                    " list has no control points");
    for (size_t i = 0; i < points.size(); ++i) {
        if (!std::isfinite(points[i].x))
            throw TransferFunctionError(std::string("transfer function ") + list_name + " point " +
                                        std::to_string(i) + " has a non-finite x");
        if (i > 0 && !(points[i].x > points[i - 1].x))
            throw TransferFunctionError(std::string("transfer function ") + list_name + " point " +
                                        std::to_string(i) + ": x " + std::to_string(points[i].x) +
                                        " is not greater than the previous point's x " +
                                        std::to_string(points[i - 1].x));
    }
}

// Piecewise linear interpolation of value(point) over the points' x, clamped at the ends.
template <typename Point, typename Value>
auto interpolate(const std::vector<Point>& points, float x, Value value) {
    if (x <= points.front().x) return value(points.front());
    if (x >= points.back().x) return value(points.back());
    const auto upper = std::upper_bound(points.begin(), points.end(), x,
                                        [](float v, const Point& p) { return v < p.x; });
    const Point& b = *upper;
    const Point& a = *(upper - 1);
    const float f = (x - a.x) / (b.x - a.x);
    return value(a) + (value(b) - value(a)) * f;
}

}  // namespace

void TransferFunction::validate() const {
    validateAbscissae(colors, "colors");
    validateAbscissae(opacity, "opacity");
    for (size_t i = 0; i < colors.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (!inUnitInterval(colors[i].rgb[c]))
                throw TransferFunctionError("transfer function colors point " + std::to_string(i) +
                                            " has a component outside [0, 1]");
    for (size_t i = 0; i < opacity.size(); ++i)
        if (!inUnitInterval(opacity[i].alpha))
            throw TransferFunctionError("transfer function opacity point " + std::to_string(i) +
                                        " has an opacity outside [0, 1]");
    if (!(std::isfinite(s_min) && std::isfinite(s_max) && s_max > s_min))
        throw TransferFunctionError("transfer function range [" + std::to_string(s_min) + ", " +
                                    std::to_string(s_max) + "] is empty or not finite");
    if (!(std::isfinite(unit_distance) && unit_distance > 0.0f))
        throw TransferFunctionError("transfer function unit_distance " +
                                    std::to_string(unit_distance) + " is not positive");
}

glm::vec4 TransferFunction::evaluate(float x) const {
    const glm::vec3 rgb = interpolate(colors, x, [](const ColorPoint& p) { return p.rgb; });
    const float alpha = interpolate(opacity, x, [](const OpacityPoint& p) { return p.alpha; });
    return glm::vec4(rgb, alpha);
}

std::vector<glm::vec4> TransferFunction::sampleTable(size_t entries) const {
    if (entries < 2) throw TransferFunctionError("a transfer table needs at least 2 entries");
    if (colors.empty() || opacity.empty())
        throw TransferFunctionError("a transfer function needs at least one colour and one opacity point");
    std::vector<glm::vec4> table(entries);
    for (size_t i = 0; i < entries; ++i)
        table[i] = evaluate(static_cast<float>(static_cast<double>(i) / static_cast<double>(entries - 1)));
    return table;
}

float windowScalar(float s, float s_min, float inverse_window_width) {
    return std::clamp((s - s_min) * inverse_window_width, 0.0f, 1.0f);
}

glm::vec4 lookupTransferTable(std::span<const glm::vec4> table, float x) {
    const float position = std::clamp(x, 0.0f, 1.0f) * static_cast<float>(table.size() - 1);
    const float lower = std::min(std::floor(position), static_cast<float>(table.size() - 2));
    const float f = position - lower;
    const size_t i = static_cast<size_t>(lower);
    return table[i] + (table[i + 1] - table[i]) * f;
}

float correctOpacity(float alpha, float exponent) {
    return 1.0f - std::pow(1.0f - alpha, exponent);
}

}  // namespace facetray::scene
