// Procedural scalar fields sampled onto regular grids of any resolution, spanning the
// cube [-1, 1]^3: test data with known closed forms and no files to ship.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "volume/scalar_grid.h"

namespace facetray::volume {

// Marschner and Lobb's test signal ("An Evaluation of Reconstruction Filters for Volume
// Rendering", 1994) with their parameters f_M = 6, alpha = 0.25; values in [0, 1].
float marschnerLobb(const glm::vec3& p, float f_m = 6.0f, float alpha = 0.25f);

struct GaussianBlob {
    glm::vec3 center;
    float sigma;
    float amplitude;
};

// `count` blobs drawn from `seed` (same seed, same blobs on every platform): centres in
// [-0.6, 0.6]^3, sigma in [0.1, 0.3], amplitude in [0.5, 1].
std::vector<GaussianBlob> randomGaussianBlobs(uint32_t count, uint32_t seed);

// Sum over blobs of amplitude * exp(-|p - center|^2 / (2 sigma^2)).
float gaussianBlobSum(const std::vector<GaussianBlob>& blobs, const glm::vec3& p);

// The fields sampled on dims vertices spanning [-1, 1]^3 (dims >= 2 on every axis).
ScalarGrid sampleMarschnerLobb(const glm::uvec3& dims);
ScalarGrid sampleGaussianBlobs(const glm::uvec3& dims, const std::vector<GaussianBlob>& blobs);

}  // namespace facetray::volume
