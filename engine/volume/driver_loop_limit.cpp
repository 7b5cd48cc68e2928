#include "volume/driver_loop_limit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace facetray::volume {

uint32_t rowSlices(uint32_t rows, uint32_t columns, uint32_t trianglesPerInvocation) {
    const uint64_t triangles = std::max(trianglesPerInvocation, 1u);
    // Per invocation and triangle: ceil(rows / n) rows, each one iteration plus one per column.
    const uint64_t perRow = triangles * (uint64_t(columns) + 1);
    const uint64_t rowsPerSlice = std::max<uint64_t>(1, kLoopIterationBudget / perRow);
    return uint32_t(std::clamp<uint64_t>((rows + rowsPerSlice - 1) / rowsPerSlice, 1, std::max(rows, 1u)));
}

uint32_t sharedRowSlices(uint32_t rows, uint32_t columns, uint32_t trianglesPerInvocation, uint32_t lanes) {
    const uint64_t triangles = std::max(trianglesPerInvocation, 1u), n = std::max(lanes, 1u);
    // Per triangle: 1 + kSharedTileScanIterations + 2n + n + sum over lanes of ceil(lane's pixels / n)
    // <= 1 + kSharedTileScanIterations + 4n + ceil(rows / slices) * columns.
    const uint64_t perTriangle = kLoopIterationBudget / triangles, overhead = 1 + kSharedTileScanIterations + 4 * n;
    const uint64_t pixelBudget = perTriangle > overhead ? perTriangle - overhead : 0;
    const uint64_t rowsPerSlice = std::max<uint64_t>(1, pixelBudget / std::max(columns, 1u));
    return uint32_t(std::clamp<uint64_t>((rows + rowsPerSlice - 1) / rowsPerSlice, 1, std::max(rows, 1u)));
}

float largestSpanPixels(const mesh::Bounds& bounds, double length, const scene::PackedCamera& camera) {
    const double pixel = glm::length(glm::dvec3(glm::vec3(camera.pixel_dy)));
    if (camera.eye.w != 0.0f) return float(length / pixel);
    if (bounds.empty()) return std::numeric_limits<float>::infinity();
    const glm::dvec3 eye(glm::vec3(camera.eye)), forward(glm::vec3(camera.forward));
    double nearest = std::numeric_limits<double>::infinity(), offset = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? bounds.hi.x : bounds.lo.x, (corner & 2) ? bounds.hi.y : bounds.lo.y,
                           (corner & 4) ? bounds.hi.z : bounds.lo.z);
        const double depth = glm::dot(p - eye, forward);
        if (!(depth > 0.0)) return std::numeric_limits<float>::infinity();
        nearest = std::min(nearest, depth);
        // The box is convex and in front: its projection is the hull of its corners'.
        offset = std::max(offset, glm::length((p - eye) - depth * forward) / depth);
    }
    // The image plane lies at distance 1, where one pixel is |pixel_dy| wide.
    return float((1.0 + offset) * length / (nearest * pixel));
}

uint32_t coveredSide(float spanPixels, uint32_t margin, uint32_t side) {
    return std::isfinite(spanPixels) && spanPixels + float(margin) < float(side) ? uint32_t(std::ceil(spanPixels)) + margin
                                                                                 : side;
}

}  // namespace facetray::volume
