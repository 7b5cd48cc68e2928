// The Vulkan side of structured-brick rendering: a regular grid resident on the GPU as
// axis-aligned bricks, the per-frame constants, and the frame-graph passes that clear
// the accumulation image, march every brick front to back and finish the colour.
// The mathematics is the C++ reference in reference_marcher.h.
#pragma once

#include <memory>
#include <vector>

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "gpu/texel_buffer.h"
#include "graph/frame_graph.h"
#include "volume/empty_space.h"
#include "volume/march_params.h"
#include "volume/scalar_grid.h"

namespace facetray::volume {

struct GridBrick {
    glm::uvec3 firstVoxel{0};  // in the source grid
    glm::uvec3 dims{0};
    MarchBrick params{};
};

// Splits a grid into bricks of at most maxVoxels voxels along a kD tree (halving the
// longest axis; neighbouring bricks share their boundary voxel plane, so trilinear
// interpolation is the same as in the whole grid).
std::vector<GridBrick> splitGrid(const ScalarGrid& grid, size_t maxVoxels);
// The voxels of one brick, x fastest.
std::vector<float> brickVoxels(const ScalarGrid& grid, const GridBrick& brick);

// Bricks of a kD split sorted front to back for a camera (disjoint boxes: sorting by the
// distance of the nearest box point along the view works for both projections).
std::vector<uint32_t> frontToBack(const std::vector<GridBrick>& bricks, const scene::Camera& camera);

// Per-frame inputs shared by every volume pass: the MarchFrame uniform and the table.
class VolumeFrameResources {
public:
    explicit VolumeFrameResources(gpu::Context& context);
    void update(const MarchFrame& frame, const std::vector<glm::vec4>& table);
    // The frame as last updated: passes built per compositing mode or boundary style read them here.
    const MarchFrame& frame() const { return hostFrame_; }
    const gpu::Buffer& frameBuffer() const { return frame_; }
    // The transfer table, rgba32f texels (transfer_function.glsl).
    const gpu::TexelBuffer& table() const { return table_; }

private:
    gpu::Context& context_;
    MarchFrame hostFrame_{};
    gpu::Buffer frame_;
    gpu::TexelBuffer table_;
};

class StructuredVolume {
public:
    // Bricks hold at most maxBrickVoxels voxels, and no more than the device reads from one texel buffer.
    StructuredVolume(gpu::Context& context, const ScalarGrid& grid, size_t maxBrickVoxels = size_t(1) << 24);
    const std::vector<GridBrick>& bricks() const { return bricks_; }
    // One buffer per brick: each stays below the device's storage-buffer range.
    // r32f texels: the 8 voxels of a sample differ per lane, which llvmpipe fetches with
    // gathers where storage-buffer loads are loops over the lanes.
    const gpu::TexelBuffer& voxels(uint32_t brick) const { return voxels_[brick]; }
    const gpu::Buffer& occupancy(uint32_t brick) const { return occupancy_[brick]; }
    // Marks the macro cells whose samples all have zero opacity under this frame's
    // transfer function and window (empty_space.h).
    void updateOccupancy(const MarchFrame& frame, std::span<const glm::vec4> table);
    VkDeviceSize residentBytes() const;

private:
    gpu::Context& context_;
    std::vector<GridBrick> bricks_;
    std::vector<gpu::TexelBuffer> voxels_;
    std::vector<MacroCellGrid> macroCells_;
    std::vector<gpu::Buffer> occupancy_;
};

// The pipelines, created once and shared by every frame.
class VolumePipelines {
public:
    explicit VolumePipelines(gpu::Context& context);
    const gpu::ComputePipeline& march() const { return march_; }
    const gpu::ComputePipeline& finish() const { return finish_; }

private:
    gpu::ComputePipeline march_;
    gpu::ComputePipeline finish_;
};

// Adds "clear_accumulation": returns the cleared accumulation image handle.
graph::ResourceHandle addClearAccumulation(graph::FrameGraph& graph, graph::ResourceHandle accumulation);

// Adds one "march_structured" pass per brick, in front-to-back order.
graph::ResourceHandle addStructuredMarch(graph::FrameGraph& graph, const VolumePipelines& pipelines,
                                         const VolumeFrameResources& frame, const StructuredVolume& volume,
                                         const std::vector<uint32_t>& order, graph::ResourceHandle accumulation,
                                         uint32_t width, uint32_t height);

// Adds "finish_composite": accumulation over the background into `color`.
graph::ResourceHandle addFinishComposite(graph::FrameGraph& graph, const VolumePipelines& pipelines,
                                         const VolumeFrameResources& frame, graph::ResourceHandle accumulation,
                                         graph::ResourceHandle color, uint32_t width, uint32_t height);

}  // namespace facetray::volume
