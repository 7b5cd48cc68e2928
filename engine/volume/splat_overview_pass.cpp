#include "volume/splat_overview_pass.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "volume/driver_loop_limit.h"

namespace facetray::volume {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

namespace {

struct ClassifyParams {
    glm::uvec4 counts;
    glm::vec4 context;
};

}  // namespace

SplatPipelines::SplatPipelines(gpu::Context& context)
    : classify_(context, {"splat_classify.comp",
                          {gpu::BindingType::StorageBuffer, gpu::BindingType::UniformTexelBuffer,
                           gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                           gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer},
                          sizeof(ClassifyParams)}),
      blend_(context, {"splat_blend.comp",
                       {gpu::BindingType::StorageBuffer, gpu::BindingType::UniformTexelBuffer,
                        gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                        gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                        gpu::BindingType::StorageImage},
                       sizeof(glm::uvec4)}) {}

DeviceSplats::DeviceSplats(gpu::Context& context, const SplatBins& bins, std::span<const glm::vec2> values)
    : splats_(uint32_t(bins.screen.size())),
      tilesX_(bins.tilesX),
      screen_(gpu::deviceArray<glm::vec4>(context, bins.screen)),
      cell_(gpu::deviceArray<uint32_t>(context, bins.cell)),
      values_(gpu::deviceArray(context, values)),
      colors_(context, std::max<VkDeviceSize>(bins.screen.size(), 1) * sizeof(glm::vec4)),
      tileStart_(gpu::deviceArray<uint32_t>(context, bins.tileStart)),
      tileSplats_(gpu::deviceArray<uint32_t>(context, bins.tileSplats)) {
    for (size_t t = 0; t + 1 < bins.tileStart.size(); ++t)
        largestTile_ = std::max(largestTile_, bins.tileStart[t + 1] - bins.tileStart[t]);
}

void DeviceSplats::updateValues(std::span<const glm::vec2> values) {
    if (std::max<VkDeviceSize>(values.size(), 1) * sizeof(glm::vec2) != values_.size())
        throw std::invalid_argument("DeviceSplats::updateValues: " + std::to_string(values.size()) +
                                    " values for a different cell count");
    if (!values.empty()) values_.upload(values.data(), values.size() * sizeof(glm::vec2));
}

VkDeviceSize DeviceSplats::residentBytes() const {
    return screen_.size() + cell_.size() + values_.size() + colors_.size() + tileStart_.size() + tileSplats_.size();
}

ResourceHandle addSplatOverview(FrameGraph& graph, const SplatPipelines& pipelines, const VolumeFrameResources& frame,
                                const DeviceSplats& splats, const SplatStyle& style, ResourceHandle accumulation,
                                uint32_t width, uint32_t height) {
    ResourceHandle colors = graph.importBuffer("splat_colors", splats.colors());
    graph.addPass(
        "splat_classify", [&](PassBuilder& b) { colors = b.write(colors); },
        [&pipelines, &frame, &splats, style](PassContext& ctx) {
            const ClassifyParams params{{splats.splatCount(), 0u, 0u, 0u}, glm::vec4(style.contextColor, style.contextOpacity)};
            gpu::BoundResource resources[] = {frame.frameBuffer(), frame.table(), splats.screen(),
                                              splats.cell(),       splats.values(),     splats.colors()};
            pipelines.classify().dispatch(ctx.commandBuffer(), resources, &params, gpu::groupCount(splats.splatCount(), 64), 1);
        });
    // Each blend loops over at most kLoopIterationBudget entries of a tile's list.
    const uint32_t chunks = std::max(1u, (splats.largestTile() + kLoopIterationBudget - 1) / kLoopIterationBudget);
    for (uint32_t chunk = 0; chunk < chunks; ++chunk)
        graph.addPass(
            "splat_blend",
            [&](PassBuilder& b) {
                b.read(colors);
                accumulation = chunk == 0 ? b.write(accumulation) : b.modify(accumulation);
            },
            [&pipelines, &frame, &splats, accumulation, width, height, chunk](PassContext& ctx) {
                const glm::uvec4 params(splats.tilesX(), chunk * kLoopIterationBudget, kLoopIterationBudget, 0u);
                gpu::BoundResource resources[] = {frame.frameBuffer(), frame.table(), splats.screen(),
                                                  splats.colors(),     splats.tileStart(),  splats.tileSplats(),
                                                  ctx.image(accumulation)};
                pipelines.blend().dispatch(ctx.commandBuffer(), resources, &params, gpu::groupCount(width, 16),
                                           gpu::groupCount(height, 16));
            });
    return accumulation;
}

}  // namespace facetray::volume
