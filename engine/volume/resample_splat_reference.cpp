#include "volume/resample_splat_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/geometry.h"

namespace facetray::volume {

namespace {

uint32_t powerOfTwoAtLeast(double value) {
    uint32_t p = 2;
    while (p < value && p < (1u << 20)) p *= 2;
    return p;
}

}  // namespace

glm::uvec3 resampleResolution(uint32_t cells, glm::dvec3 extent) {
    const double n = std::max<uint32_t>(cells, 1);
    const glm::dvec3 e = glm::max(extent, glm::dvec3(1e-30));
    const double r1 = e.x / e.y, r2 = e.y / e.z;  // width / height, height / depth
    const double x = std::cbrt(n * r1 * r1 * r2);
    const double y = std::sqrt(n * r2 / x);
    const double z = n / (x * y);
    return {powerOfTwoAtLeast(x), powerOfTwoAtLeast(y), powerOfTwoAtLeast(z)};
}

CellShapes cellShapes(const mesh::Mesh& mesh) {
    const glm::dvec3 far(std::numeric_limits<double>::max());
    std::vector<glm::dvec3> lo(mesh.cellCount, far), hi(mesh.cellCount, -far);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        const int32_t cells[2] = {mesh.owner[f], mesh.neighbour[f]};
        for (int32_t c : cells) {
            if (c < 0) continue;
            for (const uint32_t* v = mesh.faceBegin(f); v != mesh.faceBegin(f) + mesh.faceSize(f); ++v) {
                lo[c] = glm::min(lo[c], mesh.points[*v]);
                hi[c] = glm::max(hi[c], mesh.points[*v]);
            }
        }
    }
    const std::vector<double> volumes = mesh::cellVolumes(mesh);
    CellShapes shapes;
    shapes.centre.resize(mesh.cellCount);
    shapes.radius.resize(mesh.cellCount);
    shapes.volume.resize(mesh.cellCount);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        shapes.centre[c] = glm::vec3(0.5 * (lo[c] + hi[c]));
        shapes.radius[c] = float(0.5 * glm::length(hi[c] - lo[c]));
        shapes.volume[c] = float(std::abs(volumes[c]));
    }
    return shapes;
}

BrickSplats makeBrickSplats(const mesh::bricks::Brick& brick, const CellShapes& shapes,
                            std::span<const glm::vec2> cellValues, const ResampleGrid& grid) {
    BrickSplats out;
    float lo = std::numeric_limits<float>::max(), hi = -lo;
    for (const glm::vec2& v : cellValues) {
        lo = std::min(lo, v.x);
        hi = std::max(hi, v.x);
    }
    if (cellValues.empty()) lo = hi = 0.0f;
    out.scalarRange = {lo, hi};
    const float inverseWidth = hi > lo ? 1.0f / (hi - lo) : 0.0f;
    const glm::vec3 spacing = grid.spacing();
    const float voxelDiagonal = glm::length(spacing);
    const float voxelVolume = spacing.x * spacing.y * spacing.z;
    out.splats.reserve(brick.globalCells.size());
    for (size_t i = 0; i < brick.globalCells.size(); ++i) {
        const uint32_t c = brick.globalCells[i];
        const float factor = std::clamp(shapes.volume[c] / voxelVolume, 1.0f / 1024.0f, 1.0f);
        out.splats.push_back({glm::vec4(shapes.centre[c], shapes.radius[c] + voxelDiagonal),
                              glm::vec4((cellValues[i].x - lo) * inverseWidth, cellValues[i].y, factor, 0.0f)});
    }
    return out;
}

float splatWeight(float d2, float radius) {
    const float r2 = radius * radius;
    return d2 <= r2 ? std::exp(-2.0f * d2 / r2) : 0.0f;
}

std::vector<glm::vec2> resampleReference(const BrickSplats& splats, const ResampleGrid& grid) {
    const glm::uvec3 res = grid.resolution;
    const size_t voxels = size_t(res.x) * res.y * res.z;
    std::vector<glm::dvec3> sums(voxels, glm::dvec3(0.0));  // weight, weight * scalar, weight * DOI
    const glm::vec3 spacing = grid.spacing();
    for (const Splat& s : splats.splats) {
        const glm::vec3 c(s.centreRadius);
        const float radius = s.centreRadius.w;
        const glm::ivec3 first = glm::max(glm::ivec3(glm::ceil((c - radius - grid.boundsMin) / spacing)), glm::ivec3(0));
        const glm::ivec3 last =
            glm::min(glm::ivec3(glm::floor((c + radius - grid.boundsMin) / spacing)), glm::ivec3(res) - 1);
        for (int z = first.z; z <= last.z; ++z)
            for (int y = first.y; y <= last.y; ++y)
                for (int x = first.x; x <= last.x; ++x) {
                    const glm::vec3 d = grid.boundsMin + glm::vec3(x, y, z) * spacing - c;
                    const double w = double(splatWeight(glm::dot(d, d), radius)) * s.valueDoiWeight.z;
                    sums[x + size_t(res.x) * (y + size_t(res.y) * z)] +=
                        glm::dvec3(w, w * s.valueDoiWeight.x, w * s.valueDoiWeight.y);
                }
    }
    std::vector<glm::vec2> out(voxels, glm::vec2(splats.scalarRange.x, 0.0f));
    const double width = splats.scalarRange.y - splats.scalarRange.x;
    for (size_t i = 0; i < voxels; ++i)
        if (sums[i].x > 0.0)
            out[i] = glm::vec2(float(splats.scalarRange.x + width * sums[i].y / sums[i].x), float(sums[i].z / sums[i].x));
    return out;
}

}  // namespace facetray::volume
