#include "volume/unstructured_params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mesh/tsfsl/traversal.h"
#include "volume/driver_loop_limit.h"

namespace facetray::volume {

UnstructuredBrickParams makeUnstructuredBrickParams(const mesh::bricks::Brick& brick, const UnstructuredSampling& sampling) {
    if (!(sampling.adaptiveThreshold >= 0.0f))
        throw std::invalid_argument("adaptive sampling threshold " + std::to_string(sampling.adaptiveThreshold) +
                                    " is negative");
    const mesh::tsfsl::PackedTsfsl& packed = brick.tsfsl;
    uint32_t maxFaces = 1;
    for (uint32_t address : packed.cellAddress)
        maxFaces = std::max(maxFaces, uint32_t(mesh::tsfsl::facesOfCell(packed.words, {address, true}).size()));
    const uint32_t cells = uint32_t(packed.cellAddress.size());
    UnstructuredBrickParams params{};
    params.box_min = glm::vec4(glm::vec3(brick.box.lo), sampling.adaptiveThreshold);
    params.box_max = glm::vec4(glm::vec3(brick.box.hi), kDefaultTTolerance);
    params.mode_counts = glm::uvec4(uint32_t(sampling.mode), packed.pointCount, 4u * cells + 64u, maxFaces);
    params.cells_min = glm::vec4(glm::vec3(brick.cellBounds.lo), 0.0f);
    params.cells_max = glm::vec4(glm::vec3(brick.cellBounds.hi), 0.0f);
    return params;
}

float projectedCellPixels(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera) {
    const double pixel = glm::length(glm::dvec3(glm::vec3(camera.pixel_dy)));
    if (camera.eye.w != 0.0f) return float(brick.maxCellDiameter / pixel);
    const glm::dvec3 eye(glm::vec3(camera.eye)), forward(glm::vec3(camera.forward));
    double nearest = std::numeric_limits<double>::infinity();
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? brick.box.hi.x : brick.box.lo.x, (corner & 2) ? brick.box.hi.y : brick.box.lo.y,
                           (corner & 4) ? brick.box.hi.z : brick.box.lo.z);
        nearest = std::min(nearest, glm::dot(p - eye, forward));
    }
    // The image plane lies at distance 1, where one pixel is |pixel_dy| wide.
    if (!(nearest > 0.0)) return std::numeric_limits<float>::infinity();
    return float(brick.maxCellDiameter / (nearest * pixel));
}

float largestFacePixels(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera) {
    return largestSpanPixels(brick.cellBounds, brick.maxCellDiameter, camera);
}

}  // namespace facetray::volume
