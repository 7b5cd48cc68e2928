// Where the TSFSL traversal keeps rays between its dispatches (traversal_budget.h): a ray
// that has used its loop budget stops at a cell boundary, writes its state and joins a list;
// the next dispatch of the same brick and layer (vkCmdDispatchIndirect) reads the list and
// carries those rays on. A brick and layer gets kInitialTraversalDispatches dispatches, more
// where its rays needed more before (TraversalDispatches): a frame whose rays were left
// waiting after their last dispatch is rendered again with twice as many there.
// One device buffer of 32-bit words:
//   [0, listWord)       per slot (brick * layers + layer) and dispatch: {groups, 1, 1, rays},
//                       the indirect arguments of the next dispatch and the rays left waiting
//   [listWord, +2 * n)  two lists of waiting pixels (y * width + x): dispatch d appends to
//                       list d % 2, dispatch d + 1 reads it
//   [stateWord, +k * n) per pixel the state of its waiting ray (kResumeStateWords): the cell's
//                       face reference, t, the value (s0) there, steps taken, the last 8 faces,
//                       the accumulation when the layer started (for a failure record), and
//                       in a brick of tetrahedra the vertices of the entry face in the order
//                       the walk keeps them (walkTetrahedron)
// n = width * height of the largest image. Colour and opacity wait in the accumulation image.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/context.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "volume/traversal_budget.h"

namespace facetray::volume {

inline constexpr uint32_t kResumeStateWords = 20;

class TraversalResumeBuffer {
public:
    // For images of at most width x height pixels and `slots` bricks and layers; loopRunsPerRay
    // 0: no budget (one dispatch per brick and layer, no lists).
    TraversalResumeBuffer(gpu::Context& context, uint32_t width, uint32_t height, uint32_t slots,
                          uint32_t loopRunsPerRay);
    const gpu::Buffer& buffer() const { return buffer_; }
    const TraversalResumeLayout& layout() const { return layout_; }
    uint32_t loopRunsPerRay() const { return loopRunsPerRay_; }
    // The records of every slot (a download of their words).
    std::vector<uint32_t> records() const;

private:
    uint32_t loopRunsPerRay_;
    TraversalResumeLayout layout_;
    gpu::Buffer buffer_;
};

// llvmpipe's budget (loopLimitedRayBudget of its subgroup size); none on other drivers.
uint32_t deviceRayBudget(const gpu::Context& context);

// What a traversal pass needs of the buffer: its handle in the graph, the buffer, and how
// many dispatches this brick and layer gets.
struct TraversalResume {
    graph::ResourceHandle buffer;
    const TraversalResumeBuffer* resume = nullptr;
    uint32_t dispatches = 1;
};

// "clear_traversal_resume": zeroes every slot's records; returns the cleared handle.
graph::ResourceHandle addClearTraversalResume(graph::FrameGraph& graph, graph::ResourceHandle resume,
                                              const TraversalResumeBuffer& buffer);

}  // namespace facetray::volume
