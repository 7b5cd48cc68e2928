#include "volume/reference_marcher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "volume/optical_model.h"

namespace facetray::volume {
namespace {

// The same constants as march_structured.comp.
constexpr float kFarAway = 3.0e38f;
constexpr float kMaxSamples = 1.0e9f;       // per ray and brick
constexpr float kMaxSampleIndex = 4.0e9f;   // below 2^32

// The smallest k with k * step >= t (k * step is monotonic in k, so the division only
// guesses and the two corrections make the answer exact on every implementation).
float firstSampleIndex(float t, float step) {
    float k = std::ceil(t / step);
    if (k * step < t) k += 1.0f;
    if (k > 0.0f && (k - 1.0f) * step >= t) k -= 1.0f;
    return k;
}

float lerp(float a, float b, float f) { return a + (b - a) * f; }

}  // namespace

bool intersectBox(const scene::Ray& ray, const glm::vec3& lo, const glm::vec3& hi, float& t_enter, float& t_exit) {
    t_enter = 0.0f;
    t_exit = kFarAway;
    for (int a = 0; a < 3; ++a) {
        const float o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0f) {
            if (o < lo[a] || o > hi[a]) return false;
            continue;
        }
        const float inverse = 1.0f / d;
        const float t0 = (lo[a] - o) * inverse;
        const float t1 = (hi[a] - o) * inverse;
        t_enter = std::max(t_enter, std::min(t0, t1));
        t_exit = std::min(t_exit, std::max(t0, t1));
    }
    return t_enter < t_exit;
}

bool intersectBrick(const scene::Ray& ray, const MarchBrick& brick, float& t_enter, float& t_exit) {
    return intersectBox(ray, glm::vec3(brick.bounds_min), glm::vec3(brick.bounds_max), t_enter, t_exit);
}

float sampleBrick(const MarchBrick& brick, std::span<const float> voxels, const glm::vec3& p) {
    const glm::uvec3 res(brick.resolution);
    const glm::vec3 last(res - 1u);
    const glm::vec3 g = glm::clamp((p - glm::vec3(brick.bounds_min)) * glm::vec3(brick.voxel_scale),
                                   glm::vec3(0.0f), last);
    const glm::vec3 cell = glm::min(glm::floor(g), last - 1.0f);
    const glm::vec3 f = g - cell;
    const uint32_t row = res.x, slice = res.x * res.y;
    const uint32_t base = brick.resolution.w + uint32_t(cell.x) + row * (uint32_t(cell.y) + res.y * uint32_t(cell.z));
    const float x00 = lerp(voxels[base], voxels[base + 1], f.x);
    const float x10 = lerp(voxels[base + row], voxels[base + row + 1], f.x);
    const float x01 = lerp(voxels[base + slice], voxels[base + slice + 1], f.x);
    const float x11 = lerp(voxels[base + slice + row], voxels[base + slice + row + 1], f.x);
    return lerp(lerp(x00, x10, f.y), lerp(x01, x11, f.y), f.z);
}

RayMarchResult marchRay(const MarchFrame& frame, const MarchBrick& brick, std::span<const float> voxels,
                        std::span<const glm::vec4> table, const scene::Ray& ray, glm::vec4 accumulation) {
    RayMarchResult result{accumulation, 0};
    float t_enter, t_exit;
    if (!intersectBrick(ray, brick, t_enter, t_exit)) return result;
    const float s_min = frame.window_and_step.x, inverse_width = frame.window_and_step.y;
    const float exponent = frame.window_and_step.z, step = frame.window_and_step.w;
    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);

    float transmittance = 1.0f - accumulation.a;
    if (!mip && transmittance < frame.background_and_termination.w) return result;
    glm::vec3 color(accumulation);
    float largest = accumulation.r;
    // The budget bounds the loop even where float t stops resolving single steps.
    const uint32_t budget = uint32_t(std::min((t_exit - t_enter) / step, kMaxSamples)) + 2u;
    uint32_t k = uint32_t(std::min(firstSampleIndex(t_enter, step), kMaxSampleIndex));
    for (uint32_t n = 0; n < budget; ++n, ++k) {
        const float t = float(k) * step;
        if (!(t < t_exit)) break;
        const glm::vec3 p = ray.origin + t * ray.direction;
        const float s = scene::windowScalar(sampleBrick(brick, voxels, p), s_min, inverse_width);
        ++result.samples;
        if (mip) {
            largest = std::max(largest, s);
            continue;
        }
        const glm::vec4 c = classifySample(frame, table, s, kFullInterest);
        const float alpha = scene::correctOpacity(c.a, exponent);
        const float weight = transmittance * alpha;
        color += weight * glm::vec3(c);
        transmittance *= 1.0f - alpha;
        if (transmittance < frame.background_and_termination.w) break;
    }
    if (result.samples == 0) return result;
    result.accumulation = mip ? glm::vec4(largest, 0.0f, 0.0f, 1.0f) : glm::vec4(color, 1.0f - transmittance);
    return result;
}

void marchBrick(const MarchFrame& frame, const MarchBrick& brick, std::span<const float> voxels,
                std::span<const glm::vec4> table, AccumulationImage& image, unsigned threads) {
    const glm::uvec4 info = frame.mode_table_size;
    if (image.width != info.z || image.height != info.w)
        throw std::invalid_argument("accumulation image size differs from the march frame's");
    if (table.size() != info.y)
        throw std::invalid_argument("transfer table size differs from the march frame's");
    const glm::uvec3 res(brick.resolution);
    if (size_t(brick.resolution.w) + size_t(res.x) * res.y * res.z > voxels.size())
        throw std::invalid_argument("brick voxels reach past the end of the voxel buffer");
    auto rows = [&](uint32_t first, uint32_t stride) {
        for (uint32_t y = first; y < image.height; y += stride)
            for (uint32_t x = 0; x < image.width; ++x) {
                const scene::Ray ray = scene::packedCameraRay(frame.camera, x, y);
                image.at(x, y) = marchRay(frame, brick, voxels, table, ray, image.at(x, y)).accumulation;
            }
    };
    threads = std::max(1u, threads);
    std::vector<std::jthread> workers;
    for (unsigned i = 1; i < threads; ++i) workers.emplace_back(rows, i, threads);
    rows(0, threads);
}

glm::vec4 finishPixel(const MarchFrame& frame, std::span<const glm::vec4> table, const glm::vec4& accumulation) {
    const glm::vec3 background(frame.background_and_termination);
    if (frame.mode_table_size.x != uint32_t(MarchMode::MaximumIntensity))
        return glm::vec4(glm::vec3(accumulation) + (1.0f - accumulation.a) * background, accumulation.a);
    if (accumulation.a == 0.0f) return glm::vec4(background, 0.0f);
    const glm::vec4 c = scene::lookupTransferTable(table, accumulation.r);
    return glm::vec4(c.a * glm::vec3(c) + (1.0f - c.a) * background, c.a);
}

std::vector<glm::vec4> finishImage(const MarchFrame& frame, std::span<const glm::vec4> table,
                                   const AccumulationImage& image) {
    std::vector<glm::vec4> out(image.pixels.size());
    std::transform(image.pixels.begin(), image.pixels.end(), out.begin(),
                   [&](const glm::vec4& acc) { return finishPixel(frame, table, acc); });
    return out;
}

std::vector<glm::vec4> renderGridReference(const ScalarGrid& grid, const scene::Camera& camera,
                                           const scene::TransferFunction& transfer,
                                           const MarchSettings& settings, uint32_t width, uint32_t height,
                                           unsigned threads) {
    const std::vector<glm::vec4> table = transfer.sampleTable();
    const MarchFrame frame = makeMarchFrame(camera, transfer, settings, table.size(), width, height);
    const MarchBrick brick = makeMarchBrick(grid.boundsMin(), grid.boundsMax(), grid.dims, 0);
    AccumulationImage image(width, height);
    marchBrick(frame, brick, grid.values, table, image, threads);
    return finishImage(frame, table, image);
}

}  // namespace facetray::volume
