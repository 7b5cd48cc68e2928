// Resampling a brick's cells into a structured brick (thesis §2.3.1.5), plain C++: Gaussian
// splats at the cell centres, sized by the cell and widened by a voxel diagonal so that cells
// much smaller than a voxel still reach the eight voxels around them; scalar and DOI are
// accumulated with the splat weights and divided by the accumulated weight. The resolution
// follows the brick's cell count (eq. 2.13), each axis rounded up to a power of two. The GPU
// pass (resample_splat_pass.h) performs the same operations in fixed point.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/mesh.h"

namespace facetray::volume {

// Eq. 2.13 for n cells in a box of this extent, each axis the first power of two not below
// its value, at least 2 (vertex-centred voxels need two per axis).
glm::uvec3 resampleResolution(uint32_t cells, glm::dvec3 extent);

// Per mesh cell: the centre of its bounding box, half its diagonal and its volume.
struct CellShapes {
    std::vector<glm::vec3> centre;
    std::vector<float> radius;
    std::vector<float> volume;
};
CellShapes cellShapes(const mesh::Mesh& mesh);

// Vertex-centred voxels: voxel (0,0,0) at boundsMin, resolution - 1 at boundsMax.
struct ResampleGrid {
    glm::vec3 boundsMin{0.0f}, boundsMax{1.0f};
    glm::uvec3 resolution{2};
    glm::vec3 spacing() const { return (boundsMax - boundsMin) / glm::vec3(resolution - 1u); }
};

// One splat as the GPU reads it (std430, 32 bytes): centre and support radius R, then the
// scalar mapped to [0, 1] over the brick's scalar range, the DOI, and the weight factor.
struct Splat {
    glm::vec4 centreRadius;
    glm::vec4 valueDoiWeight;  // x: normalised scalar, y: DOI, z: volume factor, w: 0
};
static_assert(sizeof(Splat) == 32);

// A brick's splats: R = cell radius + voxel diagonal; the weight factor is the cell volume
// over the voxel volume, clamped to [1/1024, 1] (small cells count less, large ones no more
// than a voxel). values: (scalar, DOI) per local cell of the brick.
struct BrickSplats {
    std::vector<Splat> splats;
    glm::vec2 scalarRange{0.0f, 1.0f};  // what normalised scalars map back to
};
BrickSplats makeBrickSplats(const mesh::bricks::Brick& brick, const CellShapes& shapes,
                            std::span<const glm::vec2> cellValues, const ResampleGrid& grid);

// The Gaussian of a splat at squared distance d2 (sigma = R / 2), 0 beyond R.
float splatWeight(float d2, float radius);

// Per voxel, x fastest: (scalar, DOI) = sums of weight * value / sum of weights; voxels no
// splat reaches get (scalarRange.x, 0).
std::vector<glm::vec2> resampleReference(const BrickSplats& splats, const ResampleGrid& grid);

}  // namespace facetray::volume
