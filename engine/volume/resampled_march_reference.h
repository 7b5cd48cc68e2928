// Resampled (structured) and empty bricks of a hybrid mesh rendering, plain C++ (thesis
// §2.3.1.5): per depth layer, the ray setup on the brick's entry shell, then on its exit shell
// from that entry, then a march of the voxels between the two inside the brick box, with the
// mesh boundary drawn where the ray enters or leaves the mesh in the box. Samples lie as in
// an unstructured cell segment: ceil(length / step) at the midpoints of equal parts.
// shaders/comp/march_resampled.comp performs the same operations.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "volume/boundary_shell.h"
#include "volume/march_params.h"
#include "volume/reference_marcher.h"
#include "volume/resample_splat_reference.h"

namespace facetray::volume {

// Faces closer than this many ulps of t behind an entry (for the exit search) or before an
// exit (for the next entry) count as the same place: interface faces present twice (a back
// face and a front face at one place, as coupled solid and fluid meshes have) then end one
// interval and start the next, whatever their rounding, and never make an empty interval.
inline constexpr uint32_t kShellGapUlps = 16;
// Where the next layer's entry search starts after an exit at tExit (> 0, finite).
float nextEntryStart(float tExit);

// Push constants of march_resampled.comp (std430, 80 bytes).
struct ResampledBrickParams {
    glm::vec4 boundsMin;   // xyz; w: 1 with voxels, 0 for an empty brick
    glm::vec4 boundsMax;   // xyz; w: 1 to tint samples (the resampled-brick view)
    glm::vec4 voxelScale;  // xyz: (resolution - 1) / extent
    glm::uvec4 resolution; // xyz; w: 1 where the march skips empty macro cells (set by the caller)
    glm::ivec4 pixelRect;  // set per dispatch
};
static_assert(sizeof(ResampledBrickParams) == 80);

// A resampled brick's parameters from its grid (whose bounds are the brick box); an empty
// brick's (grid null) only carry the box.
ResampledBrickParams makeResampledBrickParams(const mesh::Bounds& box, const ResampleGrid* grid, bool tint);

// Trilinear (scalar, DOI) of vertex-centred voxels (x fastest) at p, clamped to the grid.
glm::vec2 sampleResampled(std::span<const glm::vec2> voxels, const ResampledBrickParams& params, const glm::vec3& p);

// Composites one brick's layers into the accumulation image, each ray limited to its
// interval (surface_layers.h: rayIntervals; empty: the whole ray) as the unstructured
// traversal limits it; returns the layers run. voxels: empty for an empty brick.
// occupancy: resampledOccupancyWords (empty_space.h) of the voxels, whose empty macro cells
// the march jumps over (their samples have alpha 0: the image is the same); empty: none.
uint32_t renderResampledBrickReference(const BoundaryShell& shell, std::span<const glm::vec2> voxels,
                                       const ResampledBrickParams& params, const MarchFrame& frame,
                                       std::span<const glm::vec4> table, uint32_t maxLayers,
                                       AccumulationImage& accumulation, std::span<const glm::vec2> intervals = {},
                                       std::span<const uint32_t> occupancy = {});

}  // namespace facetray::volume
