// Resample splatting on the GPU (thesis §2.3.1.5): a brick's cell splats into its structured
// voxels, (scalar, DOI) as two floats per voxel, x fastest. Passes "resample_clear",
// "resample_splat" (shaders/comp/resample_splat.comp, fixed-point sums) and
// "resample_normalise" (shaders/comp/resample_normalise.comp). The mathematics is
// resampleReference (resample_splat_reference.h).
#pragma once

#include <glm/glm.hpp>

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "volume/resample_splat_reference.h"

namespace facetray::volume {

// Fixed-point scale of the weight sums: splat weights are at most 1, and a voxel gathers a
// few dozen full weights at most, far below 2^32 / 2^20.
inline constexpr float kSplatFixedPointScale = 1048576.0f;

struct ResamplePush {
    glm::vec4 boundsMin;   // xyz
    glm::vec4 spacing;     // xyz, w: fixed-point scale
    glm::uvec4 resolution; // xyz, w: splat count
    glm::vec4 range;       // x: scalar range start, y: its width
};
static_assert(sizeof(ResamplePush) == 64);

class ResamplePipelines {
public:
    explicit ResamplePipelines(gpu::Context& context);
    const gpu::ComputePipeline& splat() const { return splat_; }
    const gpu::ComputePipeline& normalise() const { return normalise_; }

private:
    gpu::ComputePipeline splat_;
    gpu::ComputePipeline normalise_;
};

// Adds the three passes: splats (an uploaded buffer of Splat), sums (at least 12 bytes per
// voxel, scratch) and voxels (8 bytes per voxel). Returns the new voxels handle.
graph::ResourceHandle addResampleSplat(graph::FrameGraph& graph, const ResamplePipelines& pipelines,
                                       graph::ResourceHandle splats, graph::ResourceHandle sums,
                                       graph::ResourceHandle voxels, const ResampleGrid& grid,
                                       const BrickSplats& brickSplats);

}  // namespace facetray::volume
