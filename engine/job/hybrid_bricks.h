// The device side of the memory manager (thesis §2.3.1.2, Figure 2.8): follows a MemoryPlan
// (volume/memory_manager.h) for a bricked mesh. Unstructured bricks hold their TSFSL arrays
// and values (UnstructuredVolume), structured bricks their boundary shell and voxels resampled
// on the GPU (resample_splat_pass.h), empty bricks their shell where the boundary is drawn.
// classify() may run again after a DOI or field change: whatever stays in the same form is
// kept (TSFSL arrays, shells and voxel buffers), only values are uploaded and changed bricks
// resampled. The device bytes for brick data never exceed the budget: representations
// leaving are freed before new ones are allocated, and the plan counts resampling scratch.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "gpu/context.h"
#include "gpu/memory.h"
#include "job/renderer.h"
#include "mesh/bricks/bricked_mesh.h"
#include "volume/memory_manager.h"
#include "volume/resample_splat_pass.h"
#include "volume/resampled_march_pass.h"
#include "volume/unstructured_traversal_pass.h"

namespace facetray::job {

// What classify() needs per brick: values as the unstructured traversal samples them
// (gatherBrickValues for each brick's sampling), and (scalar, DOI) per local cell for the
// importance and the splats.
struct BrickInputs {
    const std::vector<volume::BrickValues>& values;
    const std::vector<volume::UnstructuredSampling>& sampling;
    const std::vector<volume::BrickValues>& cellValues;
    glm::vec2 scalarRange;  // the field's, for the scalar histogram
    // The frame's optical model and transfer table, for the macro cells of resampled bricks
    // whose samples all have alpha 0 (empty-space skipping); null: no skipping.
    const volume::MarchFrame* frame = nullptr;
    std::span<const glm::vec4> table = {};
    // Per brick (or none): the transfer function makes its cells wholly transparent, so it is
    // planned as an empty brick, like one of DOI 0, and leaves its memory to the others.
    std::vector<bool> hidden = {};
};

class HybridBricks {
public:
    struct Settings {
        uint64_t budgetBytes = 0;    // 0: no budget
        bool drawBoundary = true;    // empty bricks keep their shell
        uint32_t resampleScale = 1;  // multiplies eq. 2.13's resolution per axis
        bool allResampled = false;   // no brick keeps its cells (planMemory)
    };
    HybridBricks(gpu::Context& context, const mesh::bricks::BrickedMesh& bricked, volume::CellShapes shapes,
                 const Settings& settings);

    // Throws volume::BudgetError when the budget holds not even the coarsest form.
    void classify(const BrickInputs& inputs);
    // A new transfer function or optical model: the macro-cell occupancy of the structured
    // bricks again (null frame: no skipping); their voxels stay.
    void updateOccupancy(const volume::MarchFrame* frame, std::span<const glm::vec4> table);
    // Whether empty bricks keep their shell; the next classify() follows it.
    void setDrawBoundary(bool drawBoundary) { settings_.drawBoundary = drawBoundary; }
    bool drawsBoundary() const { return settings_.drawBoundary; }

    volume::BrickKind kind(uint32_t brick) const { return plan_.bricks[brick].kind; }
    // Whether a brick is drawn at all (empty bricks only where the boundary is).
    bool drawn(uint32_t brick) const { return kind(brick) != volume::BrickKind::Empty || settings_.drawBoundary; }
    const volume::UnstructuredVolume& unstructured() const { return unstructured_; }
    // Structured and drawn empty bricks:
    const volume::ShellBuffers& shell(uint32_t brick) const { return *shells_[brick]; }
    const volume::BoundaryShell& hostShell(uint32_t brick) const { return *hostShells_[brick]; }
    // The voxels of a structured brick; for an empty one a buffer the march does not read.
    const gpu::Buffer& voxels(uint32_t brick) const;
    std::vector<glm::vec2> downloadVoxels(uint32_t brick) const;
    // The macro-cell occupancy of a structured brick's voxels (empty_space.h:
    // resampledOccupancyWords; empty where classify had no frame, and for other bricks), and
    // the buffer march_resampled reads it from (a buffer it does not read where it is empty).
    std::span<const uint32_t> occupancyWords(uint32_t brick) const { return occupancyWords_[brick]; }
    const gpu::Buffer& occupancy(uint32_t brick) const;
    // resolution.w is 1 where the brick has occupancy words (the march skips empty space).
    volume::ResampledBrickParams params(uint32_t brick, bool tint) const;

    uint64_t budgetBytes() const { return settings_.budgetBytes; }
    VkDeviceSize residentBytes() const;  // now
    VkDeviceSize peakBytes() const { return peakBytes_; }  // the most ever, scratch included
    BrickCounts counts() const;

    // What the last classify() did: bricks whose device form stayed, was newly uploaded, or
    // was (re)sampled on the GPU.
    struct Reuse {
        uint32_t kept = 0, uploaded = 0, resampled = 0;
    };
    const Reuse& lastReuse() const { return reuse_; }

private:
    std::vector<volume::BrickDemand> demand(const BrickInputs& inputs) const;
    void resample(const std::vector<uint32_t>& bricks, const BrickInputs& inputs);
    void notePeak(VkDeviceSize extra = 0);

    gpu::Context& context_;
    const mesh::bricks::BrickedMesh& bricked_;
    volume::CellShapes shapes_;
    Settings settings_;
    std::vector<uint64_t> shellBytes_;  // per brick, what its shell would take
    volume::MemoryPlan plan_;
    volume::UnstructuredVolume unstructured_;
    std::vector<std::unique_ptr<volume::BoundaryShell>> hostShells_;
    std::vector<std::unique_ptr<volume::ShellBuffers>> shells_;
    std::vector<gpu::Buffer> voxels_;
    std::vector<gpu::Buffer> occupancy_;  // allocated with the voxels (the plan counts them)
    std::vector<std::vector<uint32_t>> occupancyWords_;
    std::vector<std::optional<volume::ResampleGrid>> grids_;
    std::vector<uint64_t> sampledHash_;  // of the cell values the voxels were resampled from
    volume::ResamplePipelines resamplePipelines_;
    VkDeviceSize peakBytes_ = 0;
    Reuse reuse_;
};

}  // namespace facetray::job
