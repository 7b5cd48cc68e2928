#include "volume/ray_setup_pass.h"

#include <algorithm>

#include "gpu/context.h"
#include "mesh/tsfsl/layout.h"
#include "volume/driver_loop_limit.h"
#include "volume/unstructured_face_geometry.h"

namespace facetray::volume {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

namespace {

constexpr uint32_t kFaceGroupSize = 64;  // ray_setup.glsl local size
constexpr uint32_t kPixelGroupSize = 8;  // ray_setup_resolve.comp local size

struct ResolvePush {
    glm::ivec4 rect;
};

}  // namespace

RaySetupPipelines::RaySetupPipelines(gpu::Context& context)
    : subgroupSize_(context.subgroupSize()),
      depth_(context, {"ray_setup_depth.comp",
                       {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                        gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageImage, gpu::BindingType::StorageImage},
                       sizeof(RaySetupPush)}),
      face_(context, {"ray_setup_face.comp",
                      {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                       gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage,
                       gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                       gpu::BindingType::StorageImage},
                      sizeof(RaySetupPush)}),
      resolve_(context, {"ray_setup_resolve.comp",
                         {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                          gpu::BindingType::StorageImage},
                         sizeof(ResolvePush)}) {}

uint32_t largestFaceTriangleCount(std::span<const uint32_t> words, std::span<const uint32_t> faceReferences) {
    uint32_t largest = 0;
    for (uint32_t reference : faceReferences)
        largest = std::max(largest, faceTriangleCount(words[reference & mesh::tsfsl::kLinkMask]));
    return largest;
}

RaySetupImages addRaySetup(FrameGraph& graph, const RaySetupPipelines& pipelines, const RaySetupBrick& brick,
                           const RaySetupView& view, ResourceHandle previousExitDepth, ResourceHandle startTiles) {
    const graph::ImageDesc desc{view.width, view.height, VK_FORMAT_R32_UINT};
    RaySetupImages out{graph.createImage("entry_face", desc), graph.createImage("entry_depth", desc)};
    // The last entering and leaving crossings before the brick's box (ray_setup_depth.comp).
    ResourceHandle enteredBeforeBox = graph.createImage("entered_before_box", desc);
    ResourceHandle leftBeforeBox = graph.createImage("left_before_box", desc);
    // Layer 0 starts every pixel at t = 0: an image of zeros stands in for an exit depth.
    const bool firstLayer = !previousExitDepth.valid();
    ResourceHandle startDepth = firstLayer ? graph.createImage("ray_setup_start_depth", desc) : previousExitDepth;

    graph.addPass(
        "ray_setup_clear",
        [&](PassBuilder& b) {
            out.entryFace = b.write(out.entryFace);
            out.entryDepth = b.write(out.entryDepth);
            enteredBeforeBox = b.write(enteredBeforeBox);
            leftBeforeBox = b.write(leftBeforeBox);
            if (firstLayer) startDepth = b.write(startDepth);
        },
        [out, startDepth, firstLayer, enteredBeforeBox, leftBeforeBox](PassContext& ctx) {
            const uint32_t none[4] = {0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu};
            const uint32_t noCrossing[4] = {0u, 0u, 0u, 0u};
            ctx.image(out.entryFace).recordClear(ctx.commandBuffer(), none);
            ctx.image(out.entryDepth).recordClear(ctx.commandBuffer(), none);
            ctx.image(enteredBeforeBox).recordClear(ctx.commandBuffer(), noCrossing);
            ctx.image(leftBeforeBox).recordClear(ctx.commandBuffer(), noCrossing);
            if (firstLayer) {
                const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
                ctx.image(startDepth).recordClear(ctx.commandBuffer(), zero);
            }
        });

    const PixelRect whole{0, 0, int32_t(view.width) - 1, int32_t(view.height) - 1};
    const PixelRect rect = view.rect.value_or(whole);
    const glm::ivec4 clipped(std::max(rect.x0, 0), std::max(rect.y0, 0), std::min(rect.x1, whole.x1),
                             std::min(rect.y1, whole.y1));
    // Nothing to rasterise: the cleared images are the answer (and empty buffers cannot be bound).
    const bool idle = brick.boundaryFaceCount == 0 || rect.empty() || clipped.z < clipped.x || clipped.w < clipped.y;
    // Each subgroup loops over the pixel boxes of its faces' triangles: within the rect,
    // and no wider than the largest face (plus the pixels its rounding may add).
    const auto side = [&view](int32_t rectSide) { return coveredSide(view.largestFacePixels, 2u, uint32_t(rectSide)); };
    const uint32_t slices = idle ? 1u
                                 : sharedRowSlices(side(clipped.w - clipped.y + 1), side(clipped.z - clipped.x + 1),
                                                   brick.maxFaceTriangles, pipelines.subgroupSize());
    const SetupBox box = brick.walkTo.value_or(SetupBox{});
    const RaySetupPush push{view.camera,
                            glm::uvec4(view.width, view.height, brick.boundaryFaceCount, view.startUlps),
                            clipped,
                            glm::uvec4(slices, startTiles.valid() ? 1u : 0u, 0u, 0u),
                            glm::vec4(box.lo, brick.walkTo ? 1.0f : 0.0f),
                            glm::vec4(box.hi, 0.0f)};
    const glm::uvec2 groups(gpu::groupCount(brick.boundaryFaceCount, kFaceGroupSize), slices);
    // Without tiles (push.rows.y 0) the shaders read none: the start depth stands in for them.
    const ResourceHandle tiles = startTiles.valid() ? startTiles : startDepth;

    graph.addPass(
        "ray_setup_depth",
        [&](PassBuilder& b) {
            b.read(startDepth);
            if (startTiles.valid()) b.read(startTiles);
            out.entryDepth = b.modify(out.entryDepth);
            enteredBeforeBox = b.modify(enteredBeforeBox);
            leftBeforeBox = b.modify(leftBeforeBox);
        },
        [&pipelines, brick, push, startDepth, tiles, entryDepth = out.entryDepth, enteredBeforeBox, leftBeforeBox, idle,
         groups](PassContext& ctx) {
            if (idle) return;
            gpu::BoundResource resources[] = {brick.words,           brick.vertices,
                                              brick.boundaryFaces,   ctx.image(startDepth),
                                              ctx.image(tiles),      ctx.image(entryDepth),
                                              ctx.image(enteredBeforeBox), ctx.image(leftBeforeBox)};
            pipelines.depth().dispatch(ctx.commandBuffer(), resources, &push, groups.x, groups.y);
        });

    if (brick.walkTo && !idle)
        graph.addPass(
            "ray_setup_resolve",
            [&](PassBuilder& b) {
                b.read(enteredBeforeBox);
                b.read(leftBeforeBox);
                out.entryDepth = b.modify(out.entryDepth);
            },
            [&pipelines, entryDepth = out.entryDepth, enteredBeforeBox, leftBeforeBox, clipped](PassContext& ctx) {
                gpu::BoundResource resources[] = {ctx.image(entryDepth), ctx.image(enteredBeforeBox),
                                                  ctx.image(leftBeforeBox)};
                const ResolvePush resolvePush{clipped};
                pipelines.resolve().dispatch(ctx.commandBuffer(), resources, &resolvePush,
                                             gpu::groupCount(uint32_t(clipped.z - clipped.x + 1), kPixelGroupSize),
                                             gpu::groupCount(uint32_t(clipped.w - clipped.y + 1), kPixelGroupSize));
            });

    graph.addPass(
        "ray_setup_face",
        [&](PassBuilder& b) {
            b.read(startDepth);
            if (startTiles.valid()) b.read(startTiles);
            b.read(out.entryDepth);
            out.entryFace = b.modify(out.entryFace);
        },
        [&pipelines, brick, push, startDepth, tiles, entryDepth = out.entryDepth, entryFace = out.entryFace, idle,
         groups](PassContext& ctx) {
            if (idle) return;
            gpu::BoundResource resources[] = {brick.words,           brick.vertices,        brick.boundaryFaces,
                                              ctx.image(startDepth), ctx.image(tiles),      ctx.image(entryDepth),
                                              ctx.image(entryFace)};
            pipelines.face().dispatch(ctx.commandBuffer(), resources, &push, groups.x, groups.y);
        });
    return out;
}

}  // namespace facetray::volume
