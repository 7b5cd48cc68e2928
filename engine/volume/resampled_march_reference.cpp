#include "volume/resampled_march_reference.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "volume/optical_model.h"
#include "volume/ray_setup_reference.h"
#include "volume/unstructured_traversal.h"

namespace facetray::volume {

namespace {

constexpr float kMaxSubSteps = 1048576.0f;
constexpr glm::vec3 kTint{1.0f, 0.0f, 0.0f};

// Per face address of the entry shell (the exit shell shares its addresses): the area normal
// as the shader sums it (the sign does not matter to the boundary models).
std::unordered_map<uint32_t, glm::vec3> faceNormals(const mesh::bricks::Brick& shell) {
    std::unordered_map<uint32_t, glm::vec3> normals;
    for (const BoundaryTriangle& t : boundaryTriangles(shell))
        normals[t.faceReference & kFaceReferenceAddressMask] += glm::cross(t.p1 - t.p0, t.p2 - t.p0);
    return normals;
}

struct PixelState {
    glm::vec3 color;
    float transmittance;
    float largest;
};

void compositeBoundary(PixelState& s, const MarchFrame& frame, const glm::vec3& normal, const glm::vec3& direction,
                       bool frontFace) {
    const glm::vec4 c = boundarySample(frame, normal, direction, frontFace);
    s.color += s.transmittance * c.a * glm::vec3(c);
    s.transmittance *= 1.0f - c.a;
}

// The macro cell (empty_space.h) of the voxel cell sampleResampled reads at p.
glm::uvec3 macroCellOf(const ResampledBrickParams& params, std::span<const uint32_t> occupancy, const glm::vec3& p) {
    const glm::vec3 last = glm::vec3(glm::uvec3(params.resolution) - 1u);
    const glm::vec3 g = glm::clamp((p - glm::vec3(params.boundsMin)) * glm::vec3(params.voxelScale), glm::vec3(0.0f), last);
    return glm::uvec3(glm::min(glm::floor(g), last - 1.0f)) / occupancy[3];
}

// Where the ray leaves macro cell m (its world box from the occupancy header).
float macroCellExit(const ResampledBrickParams& params, std::span<const uint32_t> occupancy, const scene::Ray& ray,
                    const glm::uvec3& m) {
    const glm::vec3 voxel(std::bit_cast<float>(occupancy[4]), std::bit_cast<float>(occupancy[5]),
                          std::bit_cast<float>(occupancy[6]));
    const glm::vec3 lo = glm::vec3(params.boundsMin) + glm::vec3(m * occupancy[3]) * voxel;
    const glm::vec3 hi = glm::min(lo + float(occupancy[3]) * voxel, glm::vec3(params.boundsMax));
    float t = 3.0e38f;  // FAR_AWAY of the shader
    for (int k = 0; k < 3; ++k) {
        if (ray.direction[k] > 0.0f) t = std::min(t, (hi[k] - ray.origin[k]) / ray.direction[k]);
        if (ray.direction[k] < 0.0f) t = std::min(t, (lo[k] - ray.origin[k]) / ray.direction[k]);
    }
    return t;
}

}  // namespace

float nextEntryStart(float tExit) {
    const uint32_t bits = std::bit_cast<uint32_t>(tExit);
    return std::bit_cast<float>(bits > kShellGapUlps ? bits - kShellGapUlps : 0u);
}

ResampledBrickParams makeResampledBrickParams(const mesh::Bounds& box, const ResampleGrid* grid, bool tint) {
    ResampledBrickParams p{glm::vec4(glm::vec3(box.lo), 0.0f), glm::vec4(glm::vec3(box.hi), tint ? 1.0f : 0.0f),
                           glm::vec4(0.0f), glm::uvec4(2u, 2u, 2u, 0u), glm::ivec4(0)};
    if (!grid) return p;
    p.boundsMin = glm::vec4(grid->boundsMin, 1.0f);
    p.boundsMax = glm::vec4(grid->boundsMax, p.boundsMax.w);
    p.voxelScale = glm::vec4(glm::vec3(grid->resolution - 1u) / (grid->boundsMax - grid->boundsMin), 0.0f);
    p.resolution = glm::uvec4(grid->resolution, 0u);
    return p;
}

glm::vec2 sampleResampled(std::span<const glm::vec2> voxels, const ResampledBrickParams& params, const glm::vec3& p) {
    const glm::uvec3 res(params.resolution);
    const glm::vec3 last = glm::vec3(res - 1u);
    const glm::vec3 g = glm::clamp((p - glm::vec3(params.boundsMin)) * glm::vec3(params.voxelScale), glm::vec3(0.0f), last);
    const glm::vec3 cell = glm::min(glm::floor(g), last - 1.0f);
    const glm::vec3 f = g - cell;
    const size_t row = res.x, slice = size_t(res.x) * res.y;
    const size_t base = size_t(cell.x) + row * (size_t(cell.y) + res.y * size_t(cell.z));
    auto at = [&](size_t i) { return voxels[i]; };
    const glm::vec2 x00 = glm::mix(at(base), at(base + 1), f.x);
    const glm::vec2 x10 = glm::mix(at(base + row), at(base + row + 1), f.x);
    const glm::vec2 x01 = glm::mix(at(base + slice), at(base + slice + 1), f.x);
    const glm::vec2 x11 = glm::mix(at(base + slice + row), at(base + slice + row + 1), f.x);
    return glm::mix(glm::mix(x00, x10, f.y), glm::mix(x01, x11, f.y), f.z);
}

uint32_t renderResampledBrickReference(const BoundaryShell& shell, std::span<const glm::vec2> voxels,
                                       const ResampledBrickParams& params, const MarchFrame& frame,
                                       std::span<const glm::vec4> table, uint32_t maxLayers,
                                       AccumulationImage& accumulation, std::span<const glm::vec2> intervals,
                                       std::span<const uint32_t> occupancy) {
    const uint32_t width = frame.mode_table_size.z, height = frame.mode_table_size.w;
    const size_t pixels = size_t(width) * height;
    if (!intervals.empty() && intervals.size() != pixels)
        throw std::invalid_argument("the ray interval image differs in size from the accumulation image");
    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);
    const float termination = frame.background_and_termination.w;
    const float infinity = std::numeric_limits<float>::infinity();
    const bool boundary = drawsBoundary(frame);
    const bool hasVoxels = params.boundsMin.w != 0.0f && !voxels.empty();
    const std::unordered_map<uint32_t, glm::vec3> normals = faceNormals(shell.entry);
    auto normalOf = [&](uint32_t reference) { return normals.at(reference & kFaceReferenceAddressMask); };
    std::vector<float> tMin(pixels);
    for (size_t i = 0; i < pixels; ++i)
        tMin[i] = !mip && 1.0f - accumulation.pixels[i].a < termination ? infinity : 0.0f;
    uint32_t layers = 0;
    for (; layers < maxLayers; ++layers) {
        const RaySetupLayer entry = referenceRaySetup(shell.entry, frame.camera, width, height, tMin);
        std::vector<float> exitStart = entry.entryT;
        for (float& t : exitStart)
            if (std::isfinite(t)) t = std::bit_cast<float>(std::bit_cast<uint32_t>(t) + kShellGapUlps);
        const RaySetupLayer exit = referenceRaySetup(shell.exit, frame.camera, width, height, exitStart);
        bool more = false;
        for (size_t i = 0; i < pixels; ++i) {
            const float tEntry = entry.entryT[i];
            tMin[i] = infinity;
            if (entry.entryFace[i] == kNoFaceReference || !std::isfinite(tEntry)) continue;
            const scene::Ray ray = scene::packedCameraRay(frame.camera, uint32_t(i % width), uint32_t(i / width));
            float tb0, tb1;
            if (!intersectBox(ray, glm::vec3(params.boundsMin), glm::vec3(params.boundsMax), tb0, tb1)) continue;
            // Only the part of the ray before the next surface layer and behind the last one.
            const glm::vec2 interval = intervals.empty() ? kWholeRay : intervals[i];
            tb0 = std::max(tb0, interval.x);
            tb1 = std::min(tb1, interval.y);
            if (tEntry >= tb1) continue;
            const bool exitFound = exit.entryFace[i] != kNoFaceReference && std::isfinite(exit.entryT[i]);
            const float tExit = exitFound ? exit.entryT[i] : tb1;
            glm::vec4& acc = accumulation.pixels[i];
            PixelState s{glm::vec3(acc), 1.0f - acc.a, acc.r};
            if (!mip && s.transmittance < termination) continue;
            bool sampled = false;
            if (boundary && (entry.entryFace[i] & kFaceReferenceOnMeshBoundaryBit) && tEntry >= tb0) {
                compositeBoundary(s, frame, normalOf(entry.entryFace[i]), ray.direction, true);
                sampled = true;
            }
            const float a = std::max(tEntry, tb0), b = std::min(tExit, tb1);
            if (hasVoxels && b > a && s.transmittance >= termination) {
                const float step = frame.window_and_step.w;
                const float n = std::min(std::max(1.0f, std::ceil((b - a) / step)), kMaxSubSteps);
                const float h = (b - a) / n;
                const float exponent = h * frame.window_and_step.z / step;
                for (float j = 0.0f; j < n; j += 1.0f) {
                    const glm::vec3 p = ray.origin + (a + (j + 0.5f) * h) * ray.direction;
                    if (!occupancy.empty()) {
                        const glm::uvec3 m = macroCellOf(params, occupancy, p);
                        if (occupancy[8 + m.x + occupancy[0] * (m.y + occupancy[1] * m.z)] == 0u) {
                            // Every sample up to the macro cell's exit has alpha 0 and changes
                            // nothing: resume two samples before the exit (a margin for
                            // rounding), at least one on.
                            const float next = std::floor((macroCellExit(params, occupancy, ray, m) - a) / h - 0.5f) - 2.0f;
                            j = std::max(j, next);  // the loop adds one
                            continue;
                        }
                    }
                    const glm::vec2 here = sampleResampled(voxels, params, p);
                    const float value = scene::windowScalar(here.x, frame.window_and_step.x, frame.window_and_step.y);
                    sampled = true;
                    if (mip) {
                        s.largest = std::max(s.largest, value);
                        continue;
                    }
                    glm::vec4 c = classifySample(frame, table, value, here.y);
                    if (params.boundsMax.w != 0.0f) c = glm::vec4(0.5f * (glm::vec3(c) + kTint), c.a);
                    const float alpha = scene::correctOpacity(c.a, exponent);
                    s.color += s.transmittance * alpha * glm::vec3(c);
                    s.transmittance *= 1.0f - alpha;
                    if (s.transmittance < termination) break;
                }
            }
            if (tExit < tb1 && s.transmittance >= termination) {
                if (boundary && exitFound && (exit.entryFace[i] & kFaceReferenceOnMeshBoundaryBit) && tExit >= tb0) {
                    compositeBoundary(s, frame, normalOf(exit.entryFace[i]), ray.direction, false);
                    sampled = true;
                }
                if (s.transmittance >= termination) {
                    tMin[i] = nextEntryStart(tExit);
                    more = true;
                }
            }
            if (sampled) acc = mip ? glm::vec4(s.largest, 0.0f, 0.0f, 1.0f) : glm::vec4(s.color, 1.0f - s.transmittance);
        }
        if (!more) {
            ++layers;
            break;
        }
    }
    return layers;
}

}  // namespace facetray::volume
