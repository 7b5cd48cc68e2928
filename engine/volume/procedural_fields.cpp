#include "volume/procedural_fields.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace facetray::volume {
namespace {

template <typename Field>
ScalarGrid sampleOnUnitCube(const glm::uvec3& dims, const char* name, Field field) {
    if (dims.x < 2 || dims.y < 2 || dims.z < 2)
        throw VolumeError(std::string(name) + ": every grid dimension must be at least 2");
    ScalarGrid grid;
    grid.dims = dims;
    grid.origin = glm::vec3(-1.0f);
    grid.spacing = 2.0f / glm::vec3(dims - 1u);
    grid.values.resize(grid.sampleCount());
    for (uint32_t k = 0; k < dims.z; ++k)
        for (uint32_t j = 0; j < dims.y; ++j)
            for (uint32_t i = 0; i < dims.x; ++i)
                grid.values[grid.index(i, j, k)] = field(grid.position(i, j, k));
    return grid;
}

}  // namespace

float marschnerLobb(const glm::vec3& p, float f_m, float alpha) {
    constexpr double pi = std::numbers::pi;
    const double r = std::sqrt(double(p.x) * p.x + double(p.y) * p.y);
    const double rho_r = std::cos(2.0 * pi * f_m * std::cos(pi * r / 2.0));
    const double value = (1.0 - std::sin(pi * p.z / 2.0) + alpha * (1.0 + rho_r)) / (2.0 * (1.0 + alpha));
    return static_cast<float>(value);
}

std::vector<GaussianBlob> randomGaussianBlobs(uint32_t count, uint32_t seed) {
    // mt19937 is specified bit for bit; the standard distributions are not, so map by hand.
    std::mt19937 rng(seed);
    auto uniform = [&rng](float lo, float hi) {
        const float u = static_cast<float>(rng() >> 8) * (1.0f / 16777216.0f);
        return lo + (hi - lo) * u;
    };
    std::vector<GaussianBlob> blobs(count);
    for (GaussianBlob& blob : blobs) {
        blob.center = glm::vec3(uniform(-0.6f, 0.6f), uniform(-0.6f, 0.6f), uniform(-0.6f, 0.6f));
        blob.sigma = uniform(0.1f, 0.3f);
        blob.amplitude = uniform(0.5f, 1.0f);
    }
    return blobs;
}

float gaussianBlobSum(const std::vector<GaussianBlob>& blobs, const glm::vec3& p) {
    double sum = 0.0;
    for (const GaussianBlob& blob : blobs) {
        const glm::vec3 d = p - blob.center;
        sum += blob.amplitude * std::exp(-double(glm::dot(d, d)) / (2.0 * blob.sigma * blob.sigma));
    }
    return static_cast<float>(sum);
}

ScalarGrid sampleMarschnerLobb(const glm::uvec3& dims) {
    return sampleOnUnitCube(dims, "Marschner-Lobb field", [](const glm::vec3& p) { return marschnerLobb(p); });
}

ScalarGrid sampleGaussianBlobs(const glm::uvec3& dims, const std::vector<GaussianBlob>& blobs) {
    return sampleOnUnitCube(dims, "Gaussian blob field",
                            [&blobs](const glm::vec3& p) { return gaussianBlobSum(blobs, p); });
}

}  // namespace facetray::volume
