// The GPU pass "binned_series" (the reference is binnedSeriesImage, binned_time_series.h): the
// post-processing of the binned time series from the accumulation with direction fields.
#pragma once

#include "gpu/compute_pipeline.h"
#include "graph/frame_graph.h"
#include "lines/binned_time_series.h"
#include "lines/tensor_accumulation_pass.h"

namespace facetray::lines {

class BinnedSeriesPipeline {
public:
    explicit BinnedSeriesPipeline(gpu::Context& context);
    const gpu::ComputePipeline& pipeline() const { return pipeline_; }

private:
    gpu::ComputePipeline pipeline_;
};

// `tensors` from addTensorAccumulation with directions.
graph::ResourceHandle addBinnedSeries(graph::FrameGraph& graph, const BinnedSeriesPipeline& pipeline, const TensorHandles& tensors,
                                      graph::ResourceHandle colour, uint32_t width, uint32_t height, const DensityParams& density,
                                      const BinnedSeriesParams& params);

}  // namespace facetray::lines
