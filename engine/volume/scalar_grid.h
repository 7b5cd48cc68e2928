// A regular 3D scalar grid, vertex centred as vtkImageData: sample (i, j, k) lies at
// origin + (i, j, k) * spacing, values are stored with x fastest, then y, then z.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace facetray::volume {

class VolumeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ScalarGrid {
    glm::uvec3 dims{0};
    glm::vec3 spacing{1.0f};
    glm::vec3 origin{0.0f};
    std::vector<float> values;

    size_t sampleCount() const { return size_t(dims.x) * dims.y * dims.z; }
    size_t index(uint32_t i, uint32_t j, uint32_t k) const {
        return i + size_t(dims.x) * (j + size_t(dims.y) * k);
    }
    float at(uint32_t i, uint32_t j, uint32_t k) const { return values[index(i, j, k)]; }
    glm::vec3 position(uint32_t i, uint32_t j, uint32_t k) const {
        return origin + glm::vec3(i, j, k) * spacing;
    }

    glm::vec3 boundsMin() const { return origin; }
    glm::vec3 boundsMax() const { return origin + glm::vec3(dims - 1u) * spacing; }

    // Smallest and largest value.
    glm::vec2 valueRange() const;

    // Throws VolumeError, prefixed by `source` (a file name or generator), when the grid
    // has fewer than 2 samples along an axis, a non-positive or non-finite spacing, a
    // value count different from the dimensions, or a non-finite value (named by index).
    void validate(const std::string& source) const;
};

}  // namespace facetray::volume
