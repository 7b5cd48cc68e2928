#include "volume/memory_manager.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "volume/empty_space.h"

namespace facetray::volume {

namespace {

// The shell, the voxels and their macro-cell occupancy (empty_space.h).
uint64_t structuredBytes(const BrickDemand& d, glm::uvec3 resolution) {
    return d.shellBytes + bufferBytes(voxelCount(resolution), kBytesPerVoxel) +
           bufferBytes(occupancyWordCount(resolution), sizeof(uint32_t));
}

uint64_t scratchBytes(const BrickDemand& d, glm::uvec3 resolution) {
    return bufferBytes(voxelCount(resolution), kScratchBytesPerVoxel) + bufferBytes(d.cells, kScratchBytesPerCell);
}

void total(std::span<const BrickDemand> demand, MemoryPlan& plan) {
    plan.brickBytes = plan.scratchBytes = 0;
    for (size_t b = 0; b < demand.size(); ++b) {
        plan.brickBytes += plan.bricks[b].bytes;
        if (plan.bricks[b].kind == BrickKind::Structured)
            plan.scratchBytes = std::max(plan.scratchBytes, scratchBytes(demand[b], plan.bricks[b].resolution));
    }
}

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

}  // namespace

uint64_t voxelCount(glm::uvec3 resolution) { return uint64_t(resolution.x) * resolution.y * resolution.z; }

MemoryPlan planMemory(std::span<const BrickDemand> demand, uint64_t budgetBytes, bool drawBoundary, bool allResampled) {
    MemoryPlan plan;
    plan.bricks.resize(demand.size());
    for (size_t b = 0; b < demand.size(); ++b) {
        const BrickDemand& d = demand[b];
        if (!d.interest)
            plan.bricks[b] = {BrickKind::Empty, glm::uvec3(0), drawBoundary ? d.shellBytes : 0};
        else if (budgetBytes == 0 && !allResampled)
            plan.bricks[b] = {BrickKind::Unstructured, glm::uvec3(0), d.unstructuredBytes};
        else
            plan.bricks[b] = {BrickKind::Structured, d.resolution, structuredBytes(d, d.resolution)};
    }
    total(demand, plan);
    if (budgetBytes == 0 && !allResampled) return plan;

    // Every brick with interest resampled must fit first; coarser voxels where it does not.
    while (budgetBytes > 0 && plan.totalBytes() > budgetBytes) {
        bool coarser = false;
        for (size_t b = 0; b < demand.size(); ++b) {
            BrickPlan& p = plan.bricks[b];
            if (p.kind != BrickKind::Structured) continue;
            const glm::uvec3 halved = glm::max(p.resolution / 2u, glm::uvec3(2));
            coarser = coarser || halved != p.resolution;
            p.resolution = halved;
            p.bytes = structuredBytes(demand[b], halved);
        }
        total(demand, plan);
        if (!coarser && plan.totalBytes() > budgetBytes)
            throw BudgetError("a GPU budget of " + mib(budgetBytes) + " holds not even the coarsest form of this mesh (" +
                              mib(plan.totalBytes()) + ")");
    }

    if (allResampled) return plan;
    // Then the original cells, most important brick first, while the budget lasts.
    std::vector<uint32_t> order(demand.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return demand[a].importance > demand[b].importance; });
    for (uint32_t b : order) {
        if (plan.bricks[b].kind != BrickKind::Structured) continue;
        const BrickPlan before = plan.bricks[b];
        plan.bricks[b] = {BrickKind::Unstructured, glm::uvec3(0), demand[b].unstructuredBytes};
        total(demand, plan);
        if (plan.totalBytes() > budgetBytes) {
            plan.bricks[b] = before;
            total(demand, plan);
        }
    }
    return plan;
}

}  // namespace facetray::volume
