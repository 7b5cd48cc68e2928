#include "volume/resample_splat_pass.h"

namespace facetray::volume {

using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

ResamplePipelines::ResamplePipelines(gpu::Context& context)
    : splat_(context, {"resample_splat.comp", {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer},
                       sizeof(ResamplePush)}),
      normalise_(context, {"resample_normalise.comp",
                           {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer}, sizeof(ResamplePush)}) {}

ResourceHandle addResampleSplat(graph::FrameGraph& graph, const ResamplePipelines& pipelines, ResourceHandle splats,
                                ResourceHandle sums, ResourceHandle voxels, const ResampleGrid& grid,
                                const BrickSplats& brickSplats) {
    const uint32_t voxelCount = grid.resolution.x * grid.resolution.y * grid.resolution.z;
    const ResamplePush push{glm::vec4(grid.boundsMin, 0.0f), glm::vec4(grid.spacing(), kSplatFixedPointScale),
                            glm::uvec4(grid.resolution, uint32_t(brickSplats.splats.size())),
                            glm::vec4(brickSplats.scalarRange.x, brickSplats.scalarRange.y - brickSplats.scalarRange.x,
                                      0.0f, 0.0f)};
    graph.addPass(
        "resample_clear", [&](PassBuilder& b) { sums = b.write(sums); },
        [sums, voxelCount](PassContext& ctx) {
            vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(sums).handle(), 0, VkDeviceSize(voxelCount) * 12, 0u);
        });
    graph.addPass(
        "resample_splat",
        [&](PassBuilder& b) {
            b.read(splats);
            sums = b.modify(sums);
        },
        [&pipelines, splats, sums, push](PassContext& ctx) {
            if (push.resolution.w == 0) return;
            gpu::BoundResource resources[] = {ctx.buffer(splats), ctx.buffer(sums)};
            pipelines.splat().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(push.resolution.w, 64));
        });
    graph.addPass(
        "resample_normalise",
        [&](PassBuilder& b) {
            b.read(sums);
            voxels = b.write(voxels);
        },
        [&pipelines, sums, voxels, push, voxelCount](PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.buffer(sums), ctx.buffer(voxels)};
            pipelines.normalise().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(voxelCount, 64));
        });
    return voxels;
}

}  // namespace facetray::volume
