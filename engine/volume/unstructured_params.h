// Parameters of the unstructured-brick traversal pass (TSFSL ray casting, thesis §2.4.2.3),
// shared bit for bit by the C++ reference (unstructured_traversal.h) and
// shaders/comp/unstructured_traverse.comp; the GLSL twin is shaders/include/unstructured_params.glsl.
//
// Shader interface (descriptor set 0):
//   binding 0  storage buffer  MarchFrame                     the frame, as the structured marcher
//   binding 1  storage buffer  uint words[]                   the brick's TSFSL array
//   binding 2  storage buffer  float vertices[]               x, y, z per vertex (12 bytes each)
//   binding 3  storage buffer  float values[]                 cell values (constant mode) or point values
//   binding 4  storage buffer  vec4 transfer_table[]
//   binding 5  storage image   r32ui entry_face               face reference per pixel (ray setup)
//   binding 6  storage image   r32ui entry_depth              floatBitsToUint(t) of the entry
//   binding 7  storage image   rgba32f accumulation           read and written
//   binding 8  storage image   r32ui exit_depth               written for every pixel
//   (bindings 9 to 11 and the parameters' tail: unstructured_traverse.comp)
//   binding 12 storage buffer  UnstructuredBrickParams (std430, 96 bytes), then the traversal-check
//                              slot, dispatch and resume layout (the dispatch's parameters)
// Local size 8x8; dispatch ceil(rect width / 8) x ceil(rect height / 8) over pixel_rect.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "mesh/bricks/bricked_mesh.h"
#include "scene/camera.h"
#include "volume/ray_setup_reference.h"

namespace facetray::volume {

// How a cell's segment is sampled (thesis §2.4.2.3, "Sampling and interpolation").
enum class SamplingMode : uint32_t {
    Constant = 0,   // cell data: the cell's value along the whole segment
    Linear = 1,     // point data: barycentric values at the entry and exit faces, linear between
    MeanValue = 2,  // point data: one mean value sample at the segment midpoint, linear to both ends
    Adaptive = 3,   // MeanValue where the cell's segment is longer than the threshold, else Linear
};

// Face references in the ray-setup and traversal images: bits 0-23 the face header address,
// bit 30 set when the cell meant lies in front of the face (the layout's link format), bit 31
// set when the face lies on the mesh boundary (ray_setup_reference.h).
inline constexpr uint32_t kNoFace = 0xFFFFFFFFu;
// exit_depth values besides floatBitsToUint(t) of the exit from the submesh:
inline constexpr uint32_t kNoFurtherLayer = 0xFFFFFFFFu;  // no entry, terminated or past the box
inline constexpr uint32_t kStepLimitExceeded = 0xFFFFFFFEu;  // more steps than the array allows: corrupt
inline constexpr uint32_t kExitNotFound = 0xFFFFFFFDu;  // a cell the ray is in has no exit face along it
// The GPU driver ended the shader's loops early (llvmpipe ends all loops of an invocation after
// 65535 iterations in all, LP_MAX_TGSI_LOOP_ITERATIONS): the shader only; the reference's
// loops always run to their end.
inline constexpr uint32_t kLoopCut = 0xFFFFFFFCu;
constexpr bool isTraversalFailure(uint32_t exitDepth) {
    return exitDepth == kStepLimitExceeded || exitDepth == kExitNotFound || exitDepth == kLoopCut;
}

// Once per brick dispatch (std430, 64 bytes).
struct UnstructuredBrickParams {
    glm::vec4 box_min;  // xyz: the brick box; w: adaptive threshold (segment length)
    glm::vec4 box_max;  // xyz: the brick box; w: t tolerance per unit of |t| + box diagonal
    // x: SamplingMode (the shader is built for it: TraversalVariant), y: pointCount (vertices
    // past it are fan centroids), z: cells stepped through at most (outer loop), w: faces per
    // cell at most (inner loop)
    glm::uvec4 mode_counts;
    // The pixels dispatched, x0, y0, x1, y1 inclusive: the brick box's screen rectangle, set per
    // dispatch (rays outside it miss the box, so the reference, which traverses every pixel,
    // gives the same image).
    glm::ivec4 pixel_rect;
    // xyz: the bounds of the brick's cells, where every face a later depth layer could enter
    // through lies (a ray that leaves the mesh past them goes on to no further layer); w: 0
    glm::vec4 cells_min;
    glm::vec4 cells_max;
};
static_assert(sizeof(UnstructuredBrickParams) == 96);

// Relative tolerance of ray parameters: neighbouring triangles' hits at one shared edge
// differ by rounding, so exits up to tolerance * (|t| + box diagonal) before the current t
// still count (otherwise a ray through an edge would find no exit from the next cell).
inline constexpr float kDefaultTTolerance = 1.0e-5f;

struct UnstructuredSampling {
    SamplingMode mode = SamplingMode::Linear;
    float adaptiveThreshold = 0.0f;  // Adaptive: segments longer than this get a mean value sample
};

// The step bound is 4 x cells + 64 (a ray crosses a non-convex cell a few times at most);
// the face bound is the largest face count of a cell in the brick. Throws
// std::invalid_argument for a negative adaptive threshold.
UnstructuredBrickParams makeUnstructuredBrickParams(const mesh::bricks::Brick& brick, const UnstructuredSampling& sampling);

// The box the ray setup walks the brick's rays to: the one the traversal clips them with.
inline SetupBox walkToBox(const UnstructuredBrickParams& params) {
    return {glm::vec3(params.box_min), glm::vec3(params.box_max)};
}

// The brick's largest cell diameter in pixels, measured at the brick-box corner nearest to
// the eye plane (thesis §2.4.2.3: bricks whose cells project to one pixel or less are worth
// sampling constant only). Infinity when the box reaches the eye plane (perspective).
float projectedCellPixels(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera);

// A bound on the pixels any face of the brick's cells spans on screen, along x or y: how
// much of the image one ray-setup invocation may have to loop over (sharedRowSlices). Every vertex
// lies in the brick's cell bounds and no two of a face are further apart than the largest
// cell diameter (largestSpanPixels). Infinity where the cell bounds reach the eye plane
// (perspective).
float largestFacePixels(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera);

}  // namespace facetray::volume
