// The GPU passes of line rasterization into the orientation tensor (the reference is
// tensor_accumulation.h): "clear_tensor_sums", "accumulate_tensor" (one invocation per
// weighted segment, integer fixed-point atomics) and "resolve_tensor" (the sums as the
// RGBA32F context and focus tensor images, (Σvx², Σvx·vy, Σvy², L), the DOI sums image
// (Σc·doi_c, Σc·doi_d, Σc·doi_s, L) and the largest L).
#pragma once

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "lines/binning.h"

namespace facetray::lines {

class TensorAccumulationPipelines {
public:
    explicit TensorAccumulationPipelines(gpu::Context& context);
    const gpu::ComputePipeline& accumulate() const { return accumulate_; }
    const gpu::ComputePipeline& resolve() const { return resolve_; }
    const gpu::ComputePipeline& blend() const { return blend_; }

private:
    gpu::ComputePipeline accumulate_;
    gpu::ComputePipeline resolve_;
    gpu::ComputePipeline blend_;
};

// Pixel-space segments resident on the device.
class SegmentBuffer {
public:
    SegmentBuffer(gpu::Context& context, const std::vector<WeightedSegment>& segments);
    const gpu::Buffer& buffer() const { return buffer_; }
    uint32_t count() const { return count_; }

private:
    gpu::Buffer buffer_;
    uint32_t count_;
};

struct TensorHandles {
    graph::ResourceHandle context;   // rgba32f image
    graph::ResourceHandle focus;     // rgba32f image
    graph::ResourceHandle doi;       // rgba32f image
    graph::ResourceHandle maxCount;  // buffer: one uint, the largest L in fixed point
    graph::ResourceHandle sums;      // buffer: the fixed-point sums (with directions: the direction fields)
};

// With `directions` the sums hold the direction fields of the binned time series too.
TensorHandles addTensorAccumulation(graph::FrameGraph& graph, const TensorAccumulationPipelines& pipelines,
                                    const SegmentBuffer& segments, uint32_t width, uint32_t height, bool directions = false);

// "blend_tensors": the focus and context tensors as one field (eq. 3.15, blendTensors).
graph::ResourceHandle addTensorBlend(graph::FrameGraph& graph, const TensorAccumulationPipelines& pipelines,
                                     const TensorHandles& tensors, uint32_t width, uint32_t height, float bContext, float bFocus);

}  // namespace facetray::lines
