#include "volume/traversal_budget.h"

#include <algorithm>
#include <string>

#include "volume/unstructured_reference.h"

namespace facetray::volume {

uint32_t loopLimitedRayBudget(uint32_t lanes) {
    if (lanes == 0) return 0;
    const uint32_t perLane = kDriverLoopIterationLimit / lanes;
    // Wide batches leave little per lane: then half of it goes to the budget, half to the last cell.
    return perLane >= 2 * kCellLoopRunMargin ? perLane - kCellLoopRunMargin : perLane / 2;
}

uint32_t raysLeftWaiting(std::span<const uint32_t> records, const TraversalResumeLayout& layout, uint32_t slot,
                         uint32_t dispatch) {
    return records[(size_t(slot) * layout.recordsPerSlot + dispatch) * kResumeRecordWords + 3];
}

bool TraversalDispatches::growWhereRaysWaited(std::span<const uint32_t> records, const TraversalResumeLayout& layout,
                                              uint32_t layers) {
    bool grown = false;
    for (uint32_t slot = 0; slot < count_.size(); ++slot) {
        const uint32_t waiting = raysLeftWaiting(records, layout, slot, count_[slot] - 1);
        if (waiting == 0) continue;
        if (count_[slot] >= kMaxTraversalDispatches)
            throw TraversalError("the traversal of brick " + std::to_string(slot / layers) + ", depth layer " +
                                 std::to_string(slot % layers) + " left " + std::to_string(waiting) +
                                 " rays unfinished after " + std::to_string(kMaxTraversalDispatches) +
                                 " dispatches, each of at most the loop iterations the GPU driver allows");
        count_[slot] = std::min(2 * count_[slot], kMaxTraversalDispatches);
        grown = true;
    }
    return grown;
}

}  // namespace facetray::volume
