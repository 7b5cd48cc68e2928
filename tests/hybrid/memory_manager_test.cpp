// The memory manager's plan (thesis §2.3.1.2): original cells by importance while the budget
// lasts, resampled bricks for the rest, empty bricks at DOI 0, and never more than the budget.
#include <gtest/gtest.h>

#include <vector>

#include "volume/memory_manager.h"

namespace facetray::volume {
namespace {

BrickDemand brick(float importance, uint64_t unstructured, bool interest = true) {
    BrickDemand d;
    d.interest = interest;
    d.importance = importance;
    d.unstructuredBytes = unstructured;
    d.shellBytes = 100;
    d.resolution = glm::uvec3(8);  // 512 voxels: 4096 bytes, one macro cell, scratch 6144 + 32 per cell
    d.cells = 10;
    return d;
}

// The shell, the voxels and the occupancy words of one macro cell (a header of 8 and its flag).
constexpr uint64_t kStructured = 100 + 512 * kBytesPerVoxel + 9 * sizeof(uint32_t);
constexpr uint64_t kScratch = 512 * kScratchBytesPerVoxel + 10 * kScratchBytesPerCell;

TEST(MemoryManager, WithoutBudgetEveryInterestingBrickKeepsItsCells) {
    const std::vector<BrickDemand> d{brick(0.1f, 50000), brick(0.9f, 60000), brick(0.5f, 1000, false)};
    const MemoryPlan plan = planMemory(d, 0, true);
    EXPECT_EQ(plan.bricks[0].kind, BrickKind::Unstructured);
    EXPECT_EQ(plan.bricks[1].kind, BrickKind::Unstructured);
    EXPECT_EQ(plan.bricks[2].kind, BrickKind::Empty);
    EXPECT_EQ(plan.bricks[2].bytes, 100u);  // its shell: the boundary is drawn
    EXPECT_EQ(plan.totalBytes(), 110100u);
    EXPECT_EQ(planMemory(d, 0, false).bricks[2].bytes, 0u);  // not drawn at all
}

TEST(MemoryManager, TheMostImportantBricksKeepTheirCellsWithinTheBudget) {
    const std::vector<BrickDemand> d{brick(0.1f, 20000), brick(0.9f, 20000), brick(0.5f, 20000), brick(0.7f, 20000)};
    // Room for everything resampled plus two upgrades (each adds 20000 - kStructured).
    const uint64_t budget = 4 * kStructured + kScratch + 2 * (20000 - kStructured) + 10;
    const MemoryPlan plan = planMemory(d, budget, true);
    EXPECT_EQ(plan.bricks[1].kind, BrickKind::Unstructured);
    EXPECT_EQ(plan.bricks[3].kind, BrickKind::Unstructured);
    EXPECT_EQ(plan.bricks[0].kind, BrickKind::Structured);
    EXPECT_EQ(plan.bricks[2].kind, BrickKind::Structured);
    EXPECT_EQ(plan.bricks[0].resolution, glm::uvec3(8));
    EXPECT_LE(plan.totalBytes(), budget);
    EXPECT_EQ(plan.scratchBytes, kScratch);
}

TEST(MemoryManager, ScratchIsDroppedWhenEveryBrickFits) {
    const std::vector<BrickDemand> d{brick(0.1f, 20000), brick(0.9f, 20000)};
    const MemoryPlan plan = planMemory(d, 40000, true);
    EXPECT_EQ(plan.bricks[0].kind, BrickKind::Unstructured);
    EXPECT_EQ(plan.bricks[1].kind, BrickKind::Unstructured);
    EXPECT_EQ(plan.scratchBytes, 0u);
    EXPECT_EQ(plan.totalBytes(), 40000u);
}

TEST(MemoryManager, ResolutionsHalveWhenEvenResampledBricksDoNotFit) {
    const std::vector<BrickDemand> d{brick(0.1f, 20000), brick(0.9f, 20000)};
    // At 8^3 two bricks and the scratch need 14856 bytes, at 4^3 2 * (100 + 512) + 1088 = 2312.
    const MemoryPlan plan = planMemory(d, 5000, true);
    EXPECT_EQ(plan.bricks[0].resolution, glm::uvec3(4));
    EXPECT_EQ(plan.bricks[1].resolution, glm::uvec3(4));
    EXPECT_LE(plan.totalBytes(), 5000u);
    EXPECT_THROW(planMemory(d, 300, true), BudgetError);
}

TEST(MemoryManager, AllResampledKeepsNoCells) {
    const std::vector<BrickDemand> d{brick(0.1f, 20000), brick(0.9f, 20000), brick(0.5f, 20000, false)};
    const MemoryPlan plan = planMemory(d, 0, false, true);
    EXPECT_EQ(plan.bricks[0].kind, BrickKind::Structured);
    EXPECT_EQ(plan.bricks[1].kind, BrickKind::Structured);
    EXPECT_EQ(plan.bricks[2].kind, BrickKind::Empty);
    EXPECT_EQ(plan.bricks[1].resolution, glm::uvec3(8));
    EXPECT_EQ(planMemory(d, 1000000, false, true).bricks[1].kind, BrickKind::Structured);
}

TEST(MemoryManager, NeverExceedsAnyBudget) {
    std::vector<BrickDemand> d;
    for (int i = 0; i < 20; ++i) d.push_back(brick(float(i % 7) / 7.0f, 3000 + 1700 * uint64_t(i), i % 5 != 0));
    for (uint64_t budget = 4000; budget < 200000; budget += 3331) {
        MemoryPlan plan;
        try {
            plan = planMemory(d, budget, true);
        } catch (const BudgetError&) {
            continue;
        }
        EXPECT_LE(plan.totalBytes(), budget) << budget;
        for (size_t b = 0; b < d.size(); ++b)
            EXPECT_EQ(plan.bricks[b].kind == BrickKind::Empty, !d[b].interest) << b;
    }
}

}  // namespace
}  // namespace facetray::volume
