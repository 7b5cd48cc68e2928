#include "volume/empty_space.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "scene/transfer_function.h"
#include "volume/optical_model.h"

namespace facetray::volume {

MacroCellGrid buildMacroCells(std::span<const float> voxels, const glm::uvec3& resolution) {
    MacroCellGrid grid;
    const glm::uvec3 cells = resolution - 1u;
    grid.dims = (cells + kMacroCellVoxels - 1u) / kMacroCellVoxels;
    grid.range.assign(size_t(grid.dims.x) * grid.dims.y * grid.dims.z, glm::vec2(INFINITY, -INFINITY));
    for (uint32_t z = 0; z < resolution.z; ++z)
        for (uint32_t y = 0; y < resolution.y; ++y)
            for (uint32_t x = 0; x < resolution.x; ++x) {
                const float v = voxels[x + size_t(resolution.x) * (y + size_t(resolution.y) * z)];
                const glm::uvec3 p(x, y, z);
                // Voxel p is read by voxel cells p - 1 and p (those that exist).
                glm::uvec3 lo, hi;
                for (int a = 0; a < 3; ++a) {
                    lo[a] = (p[a] == 0 ? 0 : p[a] - 1) / kMacroCellVoxels;
                    hi[a] = std::min(p[a], cells[a] - 1) / kMacroCellVoxels;
                }
                for (uint32_t k = lo.z; k <= hi.z; ++k)
                    for (uint32_t j = lo.y; j <= hi.y; ++j)
                        for (uint32_t i = lo.x; i <= hi.x; ++i) {
                            glm::vec2& r = grid.range[i + size_t(grid.dims.x) * (j + size_t(grid.dims.y) * k)];
                            r = glm::vec2(std::min(r.x, v), std::max(r.y, v));
                        }
            }
    return grid;
}

bool rangeMayBeVisible(float lo, float hi, float s_min, float inverse_window_width, std::span<const glm::vec4> table) {
    const float wlo = scene::windowScalar(lo, s_min, inverse_window_width);
    const float whi = scene::windowScalar(hi, s_min, inverse_window_width);
    const float last = float(table.size() - 1);
    // One entry of margin on each side covers rounding in the shader's lookup.
    const size_t first = size_t(std::max(0.0f, std::floor(wlo * last) - 1.0f));
    const size_t end = std::min(table.size() - 1, size_t(std::ceil(whi * last) + 1.0f));
    for (size_t i = first; i <= end; ++i)
        if (table[i].a > 0.0f) return true;
    return false;
}

glm::vec2 scalarRange(std::span<const glm::vec2> values) {
    glm::vec2 range(INFINITY, -INFINITY);
    for (const glm::vec2& v : values) {
        if (std::isnan(v.x)) return glm::vec2(NAN);
        range = {std::min(range.x, v.x), std::max(range.y, v.x)};
    }
    return range;
}

bool unstructuredBrickMayBeVisible(glm::vec2 range, bool samplesStayInRange, const MarchFrame& frame,
                                   std::span<const glm::vec4> table) {
    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);
    if (mip || drawsBoundary(frame) || !samplesStayInRange) return true;
    if (std::isnan(range.x) || std::isnan(range.y)) return true;
    if (range.x > range.y) return false;  // no values: no cells to sample
    return rangeMayBeVisible(range.x, range.y, frame.window_and_step.x, frame.window_and_step.y, table);
}

bool anyMacroCellMayBeVisible(std::span<const uint32_t> occupancy) {
    return occupancy.size() <= kOccupancyHeaderWords ||
           std::any_of(occupancy.begin() + kOccupancyHeaderWords, occupancy.end(), [](uint32_t w) { return w != 0u; });
}

std::vector<uint32_t> occupancyWords(const MacroCellGrid& grid, const MarchBrick& brick, const MarchFrame& frame,
                                     std::span<const glm::vec4> table) {
    std::vector<uint32_t> words(kOccupancyHeaderWords + grid.range.size());
    words[0] = grid.dims.x;
    words[1] = grid.dims.y;
    words[2] = grid.dims.z;
    words[3] = kMacroCellVoxels;
    for (int a = 0; a < 3; ++a) {
        const float voxel = 1.0f / brick.voxel_scale[a];
        std::memcpy(&words[4 + a], &voxel, sizeof(float));
    }
    const float s_min = frame.window_and_step.x, inverse_width = frame.window_and_step.y;
    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);
    for (size_t m = 0; m < grid.range.size(); ++m)
        words[kOccupancyHeaderWords + m] = mip || rangeMayBeVisible(grid.range[m].x, grid.range[m].y, s_min, inverse_width, table) ? 1u : 0u;
    return words;
}

uint64_t occupancyWordCount(const glm::uvec3& resolution) {
    const glm::uvec3 dims = (resolution - 1u + kMacroCellVoxels - 1u) / kMacroCellVoxels;
    return kOccupancyHeaderWords + uint64_t(dims.x) * dims.y * dims.z;
}

std::vector<uint32_t> resampledOccupancyWords(std::span<const glm::vec2> voxels, const glm::uvec3& resolution,
                                              const glm::vec3& voxelScale, const MarchFrame& frame,
                                              std::span<const glm::vec4> table) {
    std::vector<float> scalar(voxels.size()), doi(voxels.size());
    for (size_t i = 0; i < voxels.size(); ++i) {
        scalar[i] = voxels[i].x;
        doi[i] = voxels[i].y;
    }
    MarchBrick brick{};
    brick.voxel_scale = glm::vec4(voxelScale, 0.0f);
    std::vector<uint32_t> words = occupancyWords(buildMacroCells(scalar, resolution), brick, frame, table);
    const MacroCellGrid interest = buildMacroCells(doi, resolution);
    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);
    for (size_t m = 0; m < interest.range.size(); ++m)
        if (!mip && !(interest.range[m].y > 0.0f)) words[kOccupancyHeaderWords + m] = 0u;
    return words;
}

}  // namespace facetray::volume
