#include "lines/tensor_pyramid_pass.h"

#include <algorithm>

#include "lines/tensor_pyramid.h"

namespace facetray::lines {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

TensorPyramidPipelines::TensorPyramidPipelines(gpu::Context& context)
    : downsample_(context, {"lines_downsample.comp", {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage},
                            4 * sizeof(uint32_t)}),
      level_(context, {"lines_level.comp",
                       {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage, gpu::BindingType::StorageImage},
                       2 * sizeof(uint32_t)}) {}

std::vector<PyramidLevel> addTensorPyramid(FrameGraph& graph, const TensorPyramidPipelines& pipelines, ResourceHandle tensor,
                                           uint32_t width, uint32_t height, uint32_t levels, const std::string& subset) {
    levels = std::min(levels, fullPyramidLevels(width, height));
    std::vector<PyramidLevel> pyramid;
    for (uint32_t i = 0; i < levels; ++i) {
        PyramidLevel level{width, height, tensor, {}, {}};
        if (i > 0) {
            const PyramidLevel& fine = pyramid.back();
            level.width = (fine.width + 1) / 2;
            level.height = (fine.height + 1) / 2;
            level.tensor = graph.createImage(levelName(subset + "tensor", i + 1), {level.width, level.height, VK_FORMAT_R32G32B32A32_SFLOAT});
            graph.addPass(
                "downsample_tensor",
                [&](PassBuilder& b) {
                    b.read(fine.tensor);
                    level.tensor = b.write(level.tensor);
                },
                [&pipelines, fineImage = fine.tensor, fw = fine.width, fh = fine.height, level](PassContext& ctx) {
                    gpu::BoundResource resources[] = {ctx.image(fineImage), ctx.image(level.tensor)};
                    const uint32_t params[4] = {fw, fh, level.width, level.height};
                    pipelines.downsample().dispatch(ctx.commandBuffer(), resources, params, gpu::groupCount(level.width, 8),
                                                    gpu::groupCount(level.height, 8));
                });
        }
        level.diffusion = graph.createImage(levelName(subset + "diffusion_tensor", i + 1), {level.width, level.height, VK_FORMAT_R32G32B32A32_SFLOAT});
        level.anisotropy = graph.createImage(levelName(subset + "anisotropy", i + 1), {level.width, level.height, VK_FORMAT_R32_SFLOAT});
        graph.addPass(
            "tensor_level",
            [&](PassBuilder& b) {
                b.read(level.tensor);
                level.diffusion = b.write(level.diffusion);
                level.anisotropy = b.write(level.anisotropy);
            },
            [&pipelines, level](PassContext& ctx) {
                gpu::BoundResource resources[] = {ctx.image(level.tensor), ctx.image(level.diffusion), ctx.image(level.anisotropy)};
                const uint32_t params[2] = {level.width, level.height};
                pipelines.level().dispatch(ctx.commandBuffer(), resources, params, gpu::groupCount(level.width, 8),
                                           gpu::groupCount(level.height, 8));
            });
        pyramid.push_back(level);
    }
    return pyramid;
}

}  // namespace facetray::lines
