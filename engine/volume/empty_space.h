// Empty-space skipping for the structured marcher and resampled hybrid bricks: each brick is
// divided into macro cells
// of kMacroCellVoxels^3 voxel cells with the range of the voxels they touch; for one
// transfer function a macro cell is empty when every value in that range maps to zero
// opacity. Samples there add nothing (alpha 0 leaves colour and transparency unchanged), so
// the shader jumps over them and the image is the same as without skipping.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "volume/march_params.h"

namespace facetray::volume {

inline constexpr uint32_t kMacroCellVoxels = 8;
// The words before the macro cells' flags in occupancyWords.
inline constexpr uint32_t kOccupancyHeaderWords = 8;

struct MacroCellGrid {
    glm::uvec3 dims{0};          // macro cells per axis
    std::vector<glm::vec2> range;  // per macro cell (x fastest): min and max of its voxels
};

// Macro cell (i, j, k) covers voxel cells [i*8, (i+1)*8) and so voxels [i*8, (i+1)*8]
// (clamped to the brick): everything trilinear interpolation inside it reads.
MacroCellGrid buildMacroCells(std::span<const float> voxels, const glm::uvec3& resolution);

// Whether some value in [lo, hi] may have a non-zero opacity: the table entries that a
// lookup of any windowed value in that range interpolates between.
bool rangeMayBeVisible(float lo, float hi, float s_min, float inverse_window_width, std::span<const glm::vec4> table);

// The smallest and largest scalar (x) of (scalar, DOI) values; (inf, -inf) for none, NaN
// where one is NaN.
glm::vec2 scalarRange(std::span<const glm::vec2> values);

// Whether an unstructured brick whose (scalar, DOI) values span the scalars `range` may add
// anything to a frame: false where the frame draws no boundary, composites by opacity and every
// windowed value in the range maps to zero opacity (rangeMayBeVisible), so that the renderer may
// leave the brick out. That holds only where the traversal samples no value outside the range
// of the brick's values (samplesStayInRange): the constant and linear modes and bricks of
// tetrahedra; mean value samples in non-convex cells may leave it. A NaN range may be visible.
bool unstructuredBrickMayBeVisible(glm::vec2 range, bool samplesStayInRange, const MarchFrame& frame,
                                   std::span<const glm::vec4> table);

// The words the shader reads (binding 4 of march_structured.comp): a header of
// kOccupancyHeaderWords (dims.x, dims.y, dims.z, kMacroCellVoxels, world size of one voxel
// x, y, z as float bits, 0) and one word per macro cell, 1 where it may be visible.
std::vector<uint32_t> occupancyWords(const MacroCellGrid& grid, const MarchBrick& brick, const MarchFrame& frame,
                                     std::span<const glm::vec4> table);

// Whether some macro cell of occupancy words (occupancyWords, resampledOccupancyWords) may be
// visible: where none is, the brick's march adds nothing.
bool anyMacroCellMayBeVisible(std::span<const uint32_t> occupancy);

// How many words occupancyWords writes for a brick of this many voxels per axis (>= 2).
uint64_t occupancyWordCount(const glm::uvec3& resolution);

// The same words for the (scalar, DOI) voxels (x fastest) of a resampled hybrid brick: a
// macro cell is also empty where its DOI is 0 throughout, since the opacity is scaled by it.
// voxelScale: (resolution - 1) / extent.
std::vector<uint32_t> resampledOccupancyWords(std::span<const glm::vec2> voxels, const glm::uvec3& resolution,
                                              const glm::vec3& voxelScale, const MarchFrame& frame,
                                              std::span<const glm::vec4> table);

}  // namespace facetray::volume
