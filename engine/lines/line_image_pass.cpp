#include "lines/line_image_pass.h"

#include <glm/glm.hpp>

namespace facetray::lines {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

LineImagePipeline::LineImagePipeline(gpu::Context& context, const DensityParams& params)
    : pipeline_(context, {"lines_finish.comp",
                          {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                           gpu::BindingType::StorageImage, gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                           gpu::BindingType::StorageImage},
                          16 + 64 + 16}),
      table_(context, scene::kDefaultTransferTableSize * sizeof(glm::vec4)),
      tableSize_(uint32_t(scene::kDefaultTransferTableSize)) {
    setColours(params);
}

void LineImagePipeline::setColours(const DensityParams& params) {
    // A density map without colours draws grey; the table is bound either way.
    std::vector<glm::vec4> table(scene::kDefaultTransferTableSize, glm::vec4(1.0f));
    if (!params.colours.colors.empty()) table = params.colours.sampleTable(scene::kDefaultTransferTableSize);
    table_.upload<glm::vec4>(table);
}

ResourceHandle addLineImage(FrameGraph& graph, const LineImagePipeline& pipeline, const LineImageInputs& in,
                            ResourceHandle colour, uint32_t width, uint32_t height, const DensityParams& params, float gamma) {
    graph.addPass(
        "finish_lines",
        [&](PassBuilder& b) {
            b.read(in.context);
            b.read(in.doiSums);
            b.read(in.maxCount);
            b.read(in.coherentNoise);
            if (in.focusNoise.valid()) b.read(in.focusNoise);
            colour = b.write(colour);
        },
        [&pipeline, in, colour, width, height, params, gamma](PassContext& ctx) {
            const gpu::Image& focusNoise = ctx.image(in.focusNoise.valid() ? in.focusNoise : in.coherentNoise);
            gpu::BoundResource resources[] = {ctx.image(in.context),   ctx.image(in.doiSums),    ctx.image(in.coherentNoise), focusNoise,
                                              ctx.buffer(in.maxCount), pipeline.colourTable(), ctx.image(colour)};
            struct {
                int32_t width, height;
                uint32_t transfer, tableSize;
                glm::vec4 background, featureColour, setColour, criterionColour;
                glm::vec2 noiseWeights, unused;
            } push{int32_t(width), int32_t(height), uint32_t(params.transfer), pipeline.tableSize(),
                   glm::vec4(params.background, gamma), glm::vec4(params.doiColours.feature, in.hasFocus ? 1.0f : 0.0f),
                   glm::vec4(params.doiColours.set, 0.0f), glm::vec4(params.doiColours.criterion, 0.0f),
                   glm::vec2(1.0f - in.focusNoiseWeight, in.focusNoiseWeight), glm::vec2(0.0f)};
            pipeline.pipeline().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(width, 8),
                                         gpu::groupCount(height, 8));
        });
    return colour;
}

}  // namespace facetray::lines
