// The traversal's loop budget against llvmpipe's limit, and the dispatches per brick and layer
// that grow where rays were left waiting (engine/volume/traversal_budget.h).
#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "volume/traversal_budget.h"
#include "volume/unstructured_reference.h"

namespace facetray::unstructured_test {
namespace {

TEST(TraversalBudget, EveryLaneWithItsLastCellStaysUnderTheBatchLimit) {
    // 8 lanes: llvmpipe on AVX2 (and AVX-512, which it runs 8 wide); 16 where it runs 16 wide.
    for (uint32_t lanes : {1u, 4u, 8u, 16u}) {
        const uint32_t budget = volume::loopLimitedRayBudget(lanes);
        EXPECT_LE(uint64_t(lanes) * (budget + volume::kCellLoopRunMargin), volume::kDriverLoopIterationLimit)
            << lanes << " lanes";
        EXPECT_GT(budget + volume::kCellLoopRunMargin, volume::kDriverLoopIterationLimit / lanes - lanes)
            << lanes << " lanes: budget left unused";
    }
    // Batches so wide that the margin would leave nothing keep half of each lane's share.
    EXPECT_EQ(volume::loopLimitedRayBudget(64), 511u);
    EXPECT_EQ(volume::loopLimitedRayBudget(8), 6143u);
    EXPECT_EQ(volume::loopLimitedRayBudget(0), 0u) << "no limit, no budget";
}

// Records of `slots` slots, `perSlot` dispatches each, with `waiting` rays left by (slot, dispatch).
std::vector<uint32_t> records(uint32_t slots, uint32_t perSlot, std::initializer_list<std::array<uint32_t, 3>> waiting) {
    std::vector<uint32_t> words(size_t(slots) * perSlot * volume::kResumeRecordWords, 0);
    for (const auto& [slot, dispatch, rays] : waiting) words[(size_t(slot) * perSlot + dispatch) * 4 + 3] = rays;
    return words;
}

TEST(TraversalDispatches, DoubleOnlyWhereTheLastDispatchLeftRaysWaiting) {
    const volume::TraversalResumeLayout layout{volume::kMaxTraversalDispatches, 0, 0, 0};
    volume::TraversalDispatches dispatches(3);
    // Slot 1's only dispatch left rays; slot 2 has none waiting.
    EXPECT_TRUE(dispatches.growWhereRaysWaited(records(3, layout.recordsPerSlot, {{1, 0, 5}}), layout, 1));
    EXPECT_EQ(dispatches[0], 1u);
    EXPECT_EQ(dispatches[1], 2u);
    EXPECT_EQ(dispatches[2], 1u);
    // Rays waiting after a dispatch that is not the slot's last were carried on: no growth.
    EXPECT_FALSE(dispatches.growWhereRaysWaited(records(3, layout.recordsPerSlot, {{1, 0, 5}}), layout, 1));
    EXPECT_TRUE(dispatches.growWhereRaysWaited(records(3, layout.recordsPerSlot, {{1, 1, 2}}), layout, 1));
    EXPECT_EQ(dispatches[1], 4u);
}

TEST(TraversalDispatches, RaysStillWaitingAfterTheMostDispatchesAreAnError) {
    const volume::TraversalResumeLayout layout{volume::kMaxTraversalDispatches, 0, 0, 0};
    volume::TraversalDispatches dispatches(4, volume::kMaxTraversalDispatches);
    try {
        dispatches.growWhereRaysWaited(records(4, layout.recordsPerSlot, {{3, volume::kMaxTraversalDispatches - 1, 7}}),
                                       layout, 2);
        FAIL() << "no error";
    } catch (const volume::TraversalError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("brick 1, depth layer 1 left 7 rays unfinished"), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace facetray::unstructured_test
