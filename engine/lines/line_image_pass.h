// The GPU pass "finish_lines" (the reference is densityImage and modulate): the density
// picture through its transfer function, coloured by the four-level focus+context scheme
// (eq. 3.1), modulated by S (eq. 3.16).
#pragma once

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "lines/density.h"

namespace facetray::lines {

class LineImagePipeline {
public:
    LineImagePipeline(gpu::Context& context, const DensityParams& params);
    // Uploads the table of params.colours (white where it has no colours).
    void setColours(const DensityParams& params);
    const gpu::ComputePipeline& pipeline() const { return pipeline_; }
    const gpu::Buffer& colourTable() const { return table_; }
    uint32_t tableSize() const { return tableSize_; }

private:
    gpu::ComputePipeline pipeline_;
    gpu::Buffer table_;
    uint32_t tableSize_;
};

struct LineImageInputs {
    graph::ResourceHandle context, doiSums, maxCount, coherentNoise;
    graph::ResourceHandle focusNoise;  // invalid: none (coherentNoise has weight 1)
    float focusNoiseWeight = 0.0f;     // its weight in S (and 1 - that for coherentNoise)
    bool hasFocus = false;
};

graph::ResourceHandle addLineImage(graph::FrameGraph& graph, const LineImagePipeline& pipeline, const LineImageInputs& inputs,
                                   graph::ResourceHandle colour, uint32_t width, uint32_t height, const DensityParams& params,
                                   float gamma);

}  // namespace facetray::lines
