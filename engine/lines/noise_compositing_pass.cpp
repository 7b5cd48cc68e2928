#include "lines/noise_compositing_pass.h"

#include <stdexcept>

namespace facetray::lines {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

NoiseCompositingPipeline::NoiseCompositingPipeline(gpu::Context& context)
    : pipeline_(context, {"lines_composite.comp",
                          std::vector<gpu::BindingType>(kMaxCompositeLevels + kMaxNoiseLevels + 1, gpu::BindingType::StorageImage),
                          5 * sizeof(int32_t)}) {}

ResourceHandle addNoiseCompositing(FrameGraph& graph, const NoiseCompositingPipeline& pipeline,
                                   const std::vector<ResourceHandle>& anisotropy, const std::vector<ResourceHandle>& noise,
                                   uint32_t width, uint32_t height, const CompositingParams& params, const std::string& subset) {
    if (anisotropy.empty() || anisotropy.size() > kMaxCompositeLevels || params.n == 0 || params.n > kMaxNoiseLevels ||
        noise.size() < params.n)
        throw std::invalid_argument("composite_noise: needs 1 to 13 anisotropy levels and n (1 to 4) noise levels");
    ResourceHandle S = graph.createImage(subset + "coherent_noise", {width, height, VK_FORMAT_R32_SFLOAT});
    graph.addPass(
        "composite_noise",
        [&](PassBuilder& b) {
            for (ResourceHandle a : anisotropy) b.read(a);
            for (uint32_t i = 0; i < params.n; ++i) b.read(noise[i]);
            S = b.write(S);
        },
        [&pipeline, anisotropy, noise, S, width, height, params](PassContext& ctx) {
            std::vector<gpu::BoundResource> resources;
            for (uint32_t i = 0; i < kMaxCompositeLevels; ++i)
                resources.emplace_back(ctx.image(anisotropy[std::min<size_t>(i, anisotropy.size() - 1)]));
            for (uint32_t i = 0; i < kMaxNoiseLevels; ++i) resources.emplace_back(ctx.image(noise[std::min(i, params.n - 1)]));
            resources.emplace_back(ctx.image(S));
            const int32_t push[5] = {int32_t(width), int32_t(height), int32_t(anisotropy.size()), int32_t(params.n),
                                     int32_t(params.d)};
            pipeline.pipeline().dispatch(ctx.commandBuffer(), resources, push, gpu::groupCount(width, 8),
                                         gpu::groupCount(height, 8));
        });
    return S;
}

}  // namespace facetray::lines
