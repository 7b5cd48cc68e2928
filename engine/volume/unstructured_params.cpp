#include "volume/unstructured_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/tsfsl/traversal.h"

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
    return params;
}

}  // namespace facetray::volume
