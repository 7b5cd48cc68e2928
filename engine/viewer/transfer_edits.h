// The operations of the viewer's transfer-function editor, on a colour or an opacity point list
// (scene/transfer_function.h), without a window. Each keeps what TransferFunction::validate asks:
// at least two points, x strictly increasing within [0, 1], colours and opacities in [0, 1], a
// non-empty finite range. An edit that would break it is refused (returns false) or clamped.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/transfer_function.h"

namespace facetray::viewer {

// The least distance between neighbouring points that a move leaves.
inline constexpr float kMinPointGap = 1e-3f;

// A point in the middle of the widest gap of [0, 1] the points leave (between two points, or
// between an end of [0, 1] and the nearest point), with the value the function has there, so
// that the function is unchanged until the point is edited. Returns its index.
size_t addPoint(std::vector<scene::ColorPoint>& points);
size_t addPoint(std::vector<scene::OpacityPoint>& points);

// Removes point `index`; refused where only two points are left.
template <typename Point>
bool removePoint(std::vector<Point>& points, size_t index) {
    if (points.size() <= 2 || index >= points.size()) return false;
    points.erase(points.begin() + std::ptrdiff_t(index));
    return true;
}

// Moves point `index` towards x: clamped to [0, 1] and to kMinPointGap from its neighbours, so
// that the points keep their order. Refused (the point stays) where the neighbours leave no room
// or x is not finite.
template <typename Point>
bool movePoint(std::vector<Point>& points, size_t index, float x);

void setColor(scene::ColorPoint& point, const float rgb[3]);  // each component clamped to [0, 1]
void setOpacity(scene::OpacityPoint& point, float alpha);      // clamped to [0, 1]

// The scalar window [lo, hi]; refused unless both are finite and lo < hi.
bool setRange(scene::TransferFunction& transfer, float lo, float hi);

}  // namespace facetray::viewer
