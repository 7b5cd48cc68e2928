// llvmpipe (Mesa's lavapipe) ends every loop of a shader invocation, without a word, once all
// its loops together have iterated 65535 times (gallivm's LP_MAX_TGSI_LOOP_ITERATIONS, one
// count per batch of 8 lanes run in lockstep, so a batch counts as its longest lanes). What
// the passes whose loops follow the data do to stay under it: the rasterising passes share a
// primitive's pixel rows among invocations, the splat blend takes a tile's list in chunks,
// the traversal stops rays after a budget and resumes them (traversal_budget.h).
#pragma once

#include <cstdint>

#include "mesh/mesh.h"
#include "scene/camera.h"

namespace facetray::volume {

// Loop iterations llvmpipe allows all loops of one batch together.
inline constexpr uint32_t kDriverLoopIterationLimit = 65535;
// The loop iterations one invocation may spend, with room for its other loops.
inline constexpr uint32_t kLoopIterationBudget = 60000;

// How many invocations share each primitive, each taking every n-th pixel row of its
// triangles, so that none loops more than kLoopIterationBudget times (one iteration per row
// and one per pixel): rows x columns bound the pixel box of one triangle, trianglesPerInvocation
// how many triangles one invocation rasterises (0 counts as 1).
uint32_t rowSlices(uint32_t rows, uint32_t columns, uint32_t trianglesPerInvocation);

// As rowSlices, for passes whose subgroups of `lanes` share the pixels of each lane's
// triangle larger than `lanes` pixels (ray_setup.glsl): per triangle the batch iterates
// once for the triangle, up to kSharedTileScanIterations over the tiles of rays that go on,
// at most 2 lanes times over the small triangles' rows and pixels, and once per lane plus
// ceil(pixels / lanes) per large triangle of a lane.
inline constexpr uint32_t kSharedTileScanIterations = 32;  // 16 tiles (MAX_SCANNED_TILES) in up to 16 rows
uint32_t sharedRowSlices(uint32_t rows, uint32_t columns, uint32_t trianglesPerInvocation, uint32_t lanes);

// A bound on the pixels, along x or y, between two points at most `length` apart that lie in
// `bounds`: with depth at least d there, they project at most (1 + u) length / d apart, u the
// largest image-plane offset of the bounds. Infinity where the bounds reach the eye plane
// (perspective) or are empty.
float largestSpanPixels(const mesh::Bounds& bounds, double length, const scene::PackedCamera& camera);

// The most pixels a primitive spanning `spanPixels` (largestSpanPixels) covers along one side
// of an image or rectangle `side` pixels long, its pixel box rounded outwards by up to
// `margin` pixels.
uint32_t coveredSide(float spanPixels, uint32_t margin, uint32_t side);

}  // namespace facetray::volume
