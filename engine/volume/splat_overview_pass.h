// The GPU side of the splat overview (splat_overview.h has the mathematics): the binned
// splats and their cells' values resident on the device, and the two passes of a frame,
// "splat_classify" (colour per splat: the only pass a new time step changes) and
// "splat_blend" (per pixel, its tile's splats front to back into the accumulation image; as
// many of them as chunks of kLoopIterationBudget entries make up the longest tile list, each
// going on from the one before, since the driver cuts longer loops short).
#pragma once

#include <span>

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "volume/splat_overview.h"
#include "volume/structured_march_pass.h"

namespace facetray::volume {

class SplatPipelines {
public:
    explicit SplatPipelines(gpu::Context& context);
    const gpu::ComputePipeline& classify() const { return classify_; }
    const gpu::ComputePipeline& blend() const { return blend_; }

private:
    gpu::ComputePipeline classify_, blend_;
};

class DeviceSplats {
public:
    // values: (scalar, DOI) per cell.
    DeviceSplats(gpu::Context& context, const SplatBins& bins, std::span<const glm::vec2> values);
    // Another time step or field: the values change, the bins stay.
    void updateValues(std::span<const glm::vec2> values);

    uint32_t splatCount() const { return splats_; }
    uint32_t tilesX() const { return tilesX_; }
    uint32_t largestTile() const { return largestTile_; }  // the most splats a tile lists
    const gpu::Buffer& screen() const { return screen_; }
    const gpu::Buffer& cell() const { return cell_; }
    const gpu::Buffer& values() const { return values_; }
    const gpu::Buffer& colors() const { return colors_; }
    const gpu::Buffer& tileStart() const { return tileStart_; }
    const gpu::Buffer& tileSplats() const { return tileSplats_; }
    VkDeviceSize residentBytes() const;

private:
    uint32_t splats_, tilesX_, largestTile_ = 0;
    gpu::Buffer screen_, cell_, values_, colors_, tileStart_, tileSplats_;
};

// Classifies and blends into `accumulation` (every pixel written), which then goes to
// addFinishComposite like a volume's.
graph::ResourceHandle addSplatOverview(graph::FrameGraph& graph, const SplatPipelines& pipelines,
                                       const VolumeFrameResources& frame, const DeviceSplats& splats,
                                       const SplatStyle& style, graph::ResourceHandle accumulation, uint32_t width,
                                       uint32_t height);

}  // namespace facetray::volume
