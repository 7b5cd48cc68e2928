#include "volume/resampled_march_pass.h"

#include "volume/device_vertices.h"

namespace facetray::volume {

using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

ShellBuffers::ShellBuffers(gpu::Context& context, const BoundaryShell& shell)
    : words(gpu::deviceArray(context, shell.entry.tsfsl.words)),
      vertices(gpu::deviceArray(context, deviceVertices(shell.entry.tsfsl.vertices, {}))),
      entryFaces(gpu::deviceArray(context, shell.entry.boundaryFaces)),
      exitFaces(gpu::deviceArray(context, shell.exit.boundaryFaces)),
      faceCount(uint32_t(shell.entry.boundaryFaces.size())),
      maxFaceTriangles(largestFaceTriangleCount(shell.entry.tsfsl.words, shell.entry.boundaryFaces)) {}

VkDeviceSize ShellBuffers::bytes() const {
    return words.size() + vertices.size() + entryFaces.size() + exitFaces.size();
}

ResampledMarchPipeline::ResampledMarchPipeline(gpu::Context& context)
    : march_(context, {"march_resampled.comp",
                       {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                        gpu::BindingType::UniformTexelBuffer, gpu::BindingType::StorageBuffer,
                        gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageBuffer},
                       sizeof(ResampledBrickParams)}) {}

ResampledLayer addResampledLayer(graph::FrameGraph& graph, const RaySetupPipelines& setup,
                                 const ResampledMarchPipeline& pipeline, const VolumeFrameResources& frame,
                                 const ShellBuffers& shell, const gpu::Buffer& voxels, const gpu::Buffer& occupancy,
                                 const ResampledBrickParams& params, const RaySetupView& view,
                                 ResourceHandle previousExit, ResourceHandle rayInterval, ResourceHandle accumulation) {
    const RaySetupImages entry = addRaySetup(graph, setup, shell.entry(), view, previousExit);
    RaySetupView exitView = view;
    exitView.startUlps = kShellGapUlps;
    const RaySetupImages exit = addRaySetup(graph, setup, shell.exit(), exitView, entry.entryDepth);
    const PixelRect rect = view.rect.value_or(wholeImage(view.width, view.height));
    ResampledLayer out{accumulation, graph.createImage("next_start", {view.width, view.height, VK_FORMAT_R32_UINT})};
    ResampledBrickParams push = params;
    push.pixelRect = glm::ivec4(rect.x0, rect.y0, rect.x1, rect.y1);
    graph.addPass(
        "march_resampled",
        [&](PassBuilder& b) {
            b.read(entry.entryFace);
            b.read(entry.entryDepth);
            b.read(exit.entryFace);
            b.read(exit.entryDepth);
            b.read(rayInterval);
            out.accumulation = b.modify(accumulation);
            out.nextStart = b.write(out.nextStart);
        },
        [&pipeline, &frame, &shell, &voxels, &occupancy, entry, exit, rayInterval, acc = out.accumulation,
         next = out.nextStart, push, rect](PassContext& ctx) {
            gpu::BoundResource resources[] = {frame.frameBuffer(),         voxels,
                                              frame.table(),               shell.words,
                                              shell.vertices,              ctx.image(entry.entryFace),
                                              ctx.image(entry.entryDepth), ctx.image(exit.entryFace),
                                              ctx.image(exit.entryDepth),  ctx.image(acc),
                                              ctx.image(next),             ctx.image(rayInterval),
                                              occupancy};
            pipeline.march().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(rect.width(), 8),
                                      gpu::groupCount(rect.height(), 8));
        });
    return out;
}

}  // namespace facetray::volume
