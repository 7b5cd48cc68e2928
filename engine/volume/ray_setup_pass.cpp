#include "volume/ray_setup_pass.h"

#include <algorithm>

namespace facetray::volume {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

namespace {

constexpr uint32_t kFaceGroupSize = 64;  // ray_setup.glsl local size
constexpr uint32_t kPixelGroupSize = 8;  // ray_setup_clear.comp local size

}  // namespace

RaySetupPipelines::RaySetupPipelines(gpu::Context& context)
    : clear_(context, {"ray_setup_clear.comp", {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage}, 0}),
      depth_(context, {"ray_setup_depth.comp",
                       {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                        gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageImage},
                       sizeof(RaySetupPush)}),
      face_(context, {"ray_setup_face.comp",
                      {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                       gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage,
                       gpu::BindingType::StorageImage, gpu::BindingType::StorageImage},
                      sizeof(RaySetupPush)}) {}

RaySetupImages addRaySetup(FrameGraph& graph, const RaySetupPipelines& pipelines, const RaySetupBrick& brick,
                           const RaySetupView& view, ResourceHandle previousExitDepth) {
    const graph::ImageDesc desc{view.width, view.height, VK_FORMAT_R32_UINT};
    RaySetupImages out{graph.createImage("entry_face", desc), graph.createImage("entry_depth", desc)};
    // Layer 0 starts every pixel at t = 0: an image of zeros stands in for an exit depth.
    const bool firstLayer = !previousExitDepth.valid();
    ResourceHandle startDepth = firstLayer ? graph.createImage("ray_setup_start_depth", desc) : previousExitDepth;

    graph.addPass(
        "ray_setup_clear",
        [&](PassBuilder& b) {
            out.entryFace = b.write(out.entryFace);
            out.entryDepth = b.write(out.entryDepth);
            if (firstLayer) startDepth = b.write(startDepth);
        },
        [&pipelines, out, startDepth, firstLayer, view](PassContext& ctx) {
            gpu::BoundResource images[] = {ctx.image(out.entryFace), ctx.image(out.entryDepth)};
            pipelines.clear().dispatch(ctx.commandBuffer(), images, nullptr, gpu::groupCount(view.width, kPixelGroupSize),
                                       gpu::groupCount(view.height, kPixelGroupSize));
            if (firstLayer) {
                const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
                ctx.image(startDepth).recordClear(ctx.commandBuffer(), zero);
            }
        });

    const PixelRect whole{0, 0, int32_t(view.width) - 1, int32_t(view.height) - 1};
    const PixelRect rect = view.rect.value_or(whole);
    RaySetupPush push{view.camera, glm::uvec4(view.width, view.height, brick.boundaryFaceCount, view.startUlps),
                      glm::ivec4(std::max(rect.x0, 0), std::max(rect.y0, 0), std::min(rect.x1, whole.x1),
                                 std::min(rect.y1, whole.y1))};
    // Nothing to rasterise: the cleared images are the answer (and empty buffers cannot be bound).
    const bool idle = brick.boundaryFaceCount == 0 || rect.empty();
    const uint32_t groups = gpu::groupCount(brick.boundaryFaceCount, kFaceGroupSize);

    graph.addPass(
        "ray_setup_depth",
        [&](PassBuilder& b) {
            b.read(startDepth);
            out.entryDepth = b.modify(out.entryDepth);
        },
        [&pipelines, brick, push, startDepth, entryDepth = out.entryDepth, idle, groups](PassContext& ctx) {
            if (idle) return;
            gpu::BoundResource resources[] = {brick.words, brick.vertices, brick.boundaryFaces, ctx.image(startDepth),
                                              ctx.image(entryDepth)};
            pipelines.depth().dispatch(ctx.commandBuffer(), resources, &push, groups);
        });

    graph.addPass(
        "ray_setup_face",
        [&](PassBuilder& b) {
            b.read(startDepth);
            b.read(out.entryDepth);
            out.entryFace = b.modify(out.entryFace);
        },
        [&pipelines, brick, push, startDepth, entryDepth = out.entryDepth, entryFace = out.entryFace, idle,
         groups](PassContext& ctx) {
            if (idle) return;
            gpu::BoundResource resources[] = {brick.words,           brick.vertices,        brick.boundaryFaces,
                                              ctx.image(startDepth), ctx.image(entryDepth), ctx.image(entryFace)};
            pipelines.face().dispatch(ctx.commandBuffer(), resources, &push, groups);
        });
    return out;
}

}  // namespace facetray::volume
