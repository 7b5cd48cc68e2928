// How far one dispatch of the TSFSL traversal may carry a ray before it stops at a cell
// boundary and waits for the next dispatch (traversal_resume_pass.h). llvmpipe ends every
// loop of a shader invocation, silently, once all loops of its batch of lanes (a subgroup run
// in lockstep) have iterated 65535 times together (LP_MAX_TGSI_LOOP_ITERATIONS): a ray that
// crosses many cells with mean value sampling runs past that. Each lane counts its own loop
// runs; the batch iterates at most the sum over its lanes, so a lane that stops once it has
// counted the budget, plus what the last cell takes (kCellLoopRunMargin at most; half of each
// lane's share each where batches are so wide that the margin would leave less), keeps its
// batch under the limit.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "volume/driver_loop_limit.h"

namespace facetray::volume {

// Loop runs one cell's crossing may take after the budget check passed (faces, triangles,
// sub-steps, mean value sums): a cell that takes more can still be cut, and is reported.
inline constexpr uint32_t kCellLoopRunMargin = 2048;
// Dispatches of one brick and layer at most: with the budget for 8 lanes (6143 loop runs) a
// ray may take 64 x 6143 loop runs in one brick and layer.
inline constexpr uint32_t kMaxTraversalDispatches = 64;

// Loop runs per ray and dispatch on a driver whose batches of `lanes` lanes share
// kDriverLoopIterationLimit; lanes 0 (a driver without such a limit): 0, no budget.
uint32_t loopLimitedRayBudget(uint32_t lanes);

// Per slot and dispatch the resume buffer (traversal_resume_pass.h) holds a record {groups, 1,
// 1, rays left waiting}.
inline constexpr uint32_t kResumeRecordWords = 4;

// Word offsets of the buffer's parts, mirrored in the traversal's push constants.
struct TraversalResumeLayout {
    uint32_t recordsPerSlot = 1;
    uint32_t listWord = 0;
    uint32_t listCapacity = 0;  // pixels
    uint32_t stateWord = 0;
};

// Rays left waiting by dispatch `dispatch` of `slot`, from TraversalResumeBuffer::records.
uint32_t raysLeftWaiting(std::span<const uint32_t> records, const TraversalResumeLayout& layout, uint32_t slot,
                         uint32_t dispatch);

// Dispatches per brick and layer to begin with: 16 x 6143 loop runs per ray (on 8 lanes), more
// than the mean-value rays of a million polyhedra in 32 bricks needed. A dispatch that finds
// no ray waiting dispatches zero groups (~0.05 ms on lavapipe).
inline constexpr uint32_t kInitialTraversalDispatches = 16;

// Dispatches per slot (brick * layers + layer), `initial` each to begin with.
class TraversalDispatches {
public:
    explicit TraversalDispatches(uint32_t slots, uint32_t initial = 1) : count_(slots, initial) {}
    uint32_t operator[](uint32_t slot) const { return count_[slot]; }
    // After a frame: every slot whose rays were left waiting after its last dispatch gets
    // twice as many; returns whether any did (the frame must be rendered again). Throws
    // TraversalError where a slot already had kMaxTraversalDispatches.
    bool growWhereRaysWaited(std::span<const uint32_t> records, const TraversalResumeLayout& layout, uint32_t layers);

private:
    std::vector<uint32_t> count_;
};

}  // namespace facetray::volume
