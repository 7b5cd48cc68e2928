#include "lines/binned_series_pass.h"

#include <glm/glm.hpp>

#include "lines/tensor_accumulation.h"

namespace facetray::lines {

namespace {

struct Push {
    int32_t width, height;
    uint32_t transfer, stride;
    glm::vec4 background, tone, weights;
    glm::uvec4 lic;
    glm::vec4 criterion, feature, set;
};
static_assert(sizeof(Push) == 128);

}  // namespace

BinnedSeriesPipeline::BinnedSeriesPipeline(gpu::Context& context)
    : pipeline_(context, {"lines_binned_series.comp",
                          {gpu::BindingType::StorageImage, gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                           gpu::BindingType::StorageImage},
                          sizeof(Push)}) {}

graph::ResourceHandle addBinnedSeries(graph::FrameGraph& graph, const BinnedSeriesPipeline& pipeline, const TensorHandles& tensors,
                                      graph::ResourceHandle colour, uint32_t width, uint32_t height, const DensityParams& density,
                                      const BinnedSeriesParams& params) {
    const Push push{int32_t(width),
                    int32_t(height),
                    density.transfer == DensityTransfer::Linear ? 0u : 1u,
                    kTensorSumsWithDirections,
                    glm::vec4(density.background, 0.0f),
                    glm::vec4(params.scale, params.offset, params.gamma, params.relief),
                    glm::vec4(params.ws, params.wc, params.wl, 0.0f),
                    glm::uvec4(params.licSteps, params.lowFrequency, params.seed, 0u),
                    glm::vec4(density.doiColours.criterion, 0.0f),
                    glm::vec4(density.doiColours.feature, 0.0f),
                    glm::vec4(density.doiColours.set, 0.0f)};
    graph.addPass(
        "binned_series",
        [&](graph::PassBuilder& b) {
            b.read(tensors.doi);
            b.read(tensors.sums);
            b.read(tensors.maxCount);
            colour = b.write(colour);
        },
        [&pipeline, tensors, colour, push, width, height](graph::PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.image(tensors.doi), ctx.buffer(tensors.sums), ctx.buffer(tensors.maxCount),
                                              ctx.image(colour)};
            pipeline.pipeline().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(width, 8),
                                         gpu::groupCount(height, 8));
        });
    return colour;
}

}  // namespace facetray::lines
