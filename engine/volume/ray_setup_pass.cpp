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

// ray_setup_arguments.comp's parameters: the groups it passes on where rays go on.
struct ArgumentsPush {
    glm::uvec4 rasterise;
    glm::uvec4 resolve;
};
// Where its dispatch arguments lie in the buffer it writes (bytes).
constexpr VkDeviceSize kRasteriseArguments = 0, kResolveArguments = 4 * sizeof(uint32_t);
constexpr VkDeviceSize kArgumentsBytes = 8 * sizeof(uint32_t);

// One brick and layer's images, as its passes hand them on.
struct SetupImages {
    ResourceHandle entryFace, entryDepth;
    ResourceHandle enteredBeforeBox, leftBeforeBox;  // the last crossings before the box (ray_setup_depth.comp)
    ResourceHandle startDepth;
    ResourceHandle startTiles;  // invalid: none (the shaders then read none, push rows.y 0)
    ResourceHandle arguments;   // the indirect dispatches' (a later layer's); invalid: direct
    // What the shaders' binding of the start tiles gets: the start depth where there are none.
    ResourceHandle tilesBinding() const { return startTiles.valid() ? startTiles : startDepth; }
    void readStart(PassBuilder& b) const {
        b.read(startDepth);
        if (startTiles.valid()) b.read(startTiles);
        if (arguments.valid()) b.read(arguments);
    }
};

struct SetupDispatch {
    RaySetupPush push;
    glm::uvec2 groups;         // face groups, row slices
    glm::uvec2 resolveGroups;  // over the clipped pixels
    glm::ivec4 clipped;        // the pixels set up, inside the image: x0, y0, x1, y1
    bool idle;                 // nothing to rasterise: the cleared images are the answer
};

// Records `pipeline`'s dispatch of `groups`, or of the groups at `offset` in the arguments
// buffer where the images have one.
void dispatchSetup(PassContext& ctx, const gpu::ComputePipeline& pipeline, std::span<const gpu::BoundResource> resources,
                   const void* push, const SetupImages& images, glm::uvec2 groups, VkDeviceSize offset) {
    if (images.arguments.valid())
        pipeline.dispatchIndirect(ctx.commandBuffer(), resources, push, ctx.buffer(images.arguments), offset);
    else
        pipeline.dispatch(ctx.commandBuffer(), resources, push, groups.x, groups.y);
}

SetupDispatch setupDispatch(const RaySetupPipelines& pipelines, const RaySetupBrick& brick, const RaySetupView& view,
                            bool tiles) {
    const PixelRect whole{0, 0, int32_t(view.width) - 1, int32_t(view.height) - 1};
    const PixelRect rect = view.rect.value_or(whole);
    const glm::ivec4 clipped(std::max(rect.x0, 0), std::max(rect.y0, 0), std::min(rect.x1, whole.x1),
                             std::min(rect.y1, whole.y1));
    // Empty buffers cannot be bound either.
    const bool idle = brick.boundaryFaceCount == 0 || rect.empty() || clipped.z < clipped.x || clipped.w < clipped.y;
    // Each subgroup loops over the pixel boxes of its faces' triangles: within the rect,
    // and no wider than the largest face (plus the pixels its rounding may add).
    const auto side = [&view](int32_t rectSide) { return coveredSide(view.largestFacePixels, 2u, uint32_t(rectSide)); };
    const uint32_t slices = idle ? 1u
                                 : sharedRowSlices(side(clipped.w - clipped.y + 1), side(clipped.z - clipped.x + 1),
                                                   brick.maxFaceTriangles, pipelines.subgroupSize());
    const SetupBox box = brick.walkTo.value_or(SetupBox{});
    return {{view.camera, glm::uvec4(view.width, view.height, brick.boundaryFaceCount, view.startUlps), clipped,
             glm::uvec4(slices, tiles ? 1u : 0u, 0u, 0u), glm::vec4(box.lo, brick.walkTo ? 1.0f : 0.0f),
             glm::vec4(box.hi, 0.0f)},
            {gpu::groupCount(brick.boundaryFaceCount, kFaceGroupSize), slices},
            {gpu::groupCount(uint32_t(std::max(clipped.z - clipped.x + 1, 0)), kPixelGroupSize),
             gpu::groupCount(uint32_t(std::max(clipped.w - clipped.y + 1, 0)), kPixelGroupSize)},
            clipped,
            idle};
}

// Both rasterising dispatches bind ray_setup.glsl's inputs (bindings 0-4), then their own images.
template <typename... Own>
void dispatchRasteriser(PassContext& ctx, const gpu::ComputePipeline& pipeline, const RaySetupBrick& brick,
                        const SetupDispatch& dispatch, const SetupImages& images, Own... own) {
    if (dispatch.idle) return;
    gpu::BoundResource resources[] = {brick.words,
                                      brick.vertices,
                                      brick.boundaryFaces,
                                      ctx.image(images.startDepth),
                                      ctx.image(images.tilesBinding()),
                                      ctx.image(own)...};
    dispatchSetup(ctx, pipeline, resources, &dispatch.push, images, dispatch.groups, kRasteriseArguments);
}

void addArguments(FrameGraph& graph, const RaySetupPipelines& pipelines, const SetupDispatch& dispatch,
                  ResourceHandle raysGoOn, SetupImages& images) {
    images.arguments = graph.createBuffer("ray_setup_arguments", {kArgumentsBytes});
    graph.addPass(
        "ray_setup_arguments",
        [&](PassBuilder& b) {
            b.read(raysGoOn);
            images.arguments = b.write(images.arguments);
        },
        [&pipelines, raysGoOn, arguments = images.arguments, dispatch](PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.buffer(raysGoOn), ctx.buffer(arguments)};
            const ArgumentsPush push{glm::uvec4(dispatch.groups, 0u, 0u), glm::uvec4(dispatch.resolveGroups, 0u, 0u)};
            pipelines.arguments().dispatch(ctx.commandBuffer(), resources, &push, 1, 1);
        });
}

void addClear(FrameGraph& graph, SetupImages& images, bool firstLayer) {
    graph.addPass(
        "ray_setup_clear",
        [&](PassBuilder& b) {
            images.entryFace = b.write(images.entryFace);
            images.entryDepth = b.write(images.entryDepth);
            images.enteredBeforeBox = b.write(images.enteredBeforeBox);
            images.leftBeforeBox = b.write(images.leftBeforeBox);
            if (firstLayer) images.startDepth = b.write(images.startDepth);
        },
        [images, firstLayer](PassContext& ctx) {
            const uint32_t none[4] = {0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu};
            const uint32_t noCrossing[4] = {0u, 0u, 0u, 0u};
            ctx.image(images.entryFace).recordClear(ctx.commandBuffer(), none);
            ctx.image(images.entryDepth).recordClear(ctx.commandBuffer(), none);
            ctx.image(images.enteredBeforeBox).recordClear(ctx.commandBuffer(), noCrossing);
            ctx.image(images.leftBeforeBox).recordClear(ctx.commandBuffer(), noCrossing);
            if (firstLayer) {
                const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
                ctx.image(images.startDepth).recordClear(ctx.commandBuffer(), zero);
            }
        });
}

void addDepth(FrameGraph& graph, const RaySetupPipelines& pipelines, const RaySetupBrick& brick,
              const SetupDispatch& dispatch, SetupImages& images) {
    graph.addPass(
        "ray_setup_depth",
        [&](PassBuilder& b) {
            images.readStart(b);
            images.entryDepth = b.modify(images.entryDepth);
            images.enteredBeforeBox = b.modify(images.enteredBeforeBox);
            images.leftBeforeBox = b.modify(images.leftBeforeBox);
        },
        [&pipelines, brick, dispatch, images](PassContext& ctx) {
            dispatchRasteriser(ctx, pipelines.depth(), brick, dispatch, images, images.entryDepth,
                               images.enteredBeforeBox, images.leftBeforeBox);
        });
}

void addResolve(FrameGraph& graph, const RaySetupPipelines& pipelines, const SetupDispatch& dispatch,
                SetupImages& images) {
    graph.addPass(
        "ray_setup_resolve",
        [&](PassBuilder& b) {
            b.read(images.enteredBeforeBox);
            b.read(images.leftBeforeBox);
            if (images.arguments.valid()) b.read(images.arguments);
            images.entryDepth = b.modify(images.entryDepth);
        },
        [&pipelines, images, dispatch](PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.image(images.entryDepth), ctx.image(images.enteredBeforeBox),
                                              ctx.image(images.leftBeforeBox)};
            const ResolvePush push{dispatch.clipped};
            dispatchSetup(ctx, pipelines.resolve(), resources, &push, images, dispatch.resolveGroups,
                          kResolveArguments);
        });
}

void addFace(FrameGraph& graph, const RaySetupPipelines& pipelines, const RaySetupBrick& brick,
             const SetupDispatch& dispatch, SetupImages& images) {
    graph.addPass(
        "ray_setup_face",
        [&](PassBuilder& b) {
            images.readStart(b);
            b.read(images.entryDepth);
            images.entryFace = b.modify(images.entryFace);
        },
        [&pipelines, brick, dispatch, images](PassContext& ctx) {
            dispatchRasteriser(ctx, pipelines.face(), brick, dispatch, images, images.entryDepth, images.entryFace);
        });
}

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
                         sizeof(ResolvePush)}),
      arguments_(context, {"ray_setup_arguments.comp",
                           {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer},
                           sizeof(ArgumentsPush)}) {}

uint32_t largestFaceTriangleCount(std::span<const uint32_t> words, std::span<const uint32_t> faceReferences) {
    uint32_t largest = 0;
    for (uint32_t reference : faceReferences)
        largest = std::max(largest, faceTriangleCount(words[reference & mesh::tsfsl::kLinkMask]));
    return largest;
}

RaySetupImages addRaySetup(FrameGraph& graph, const RaySetupPipelines& pipelines, const RaySetupBrick& brick,
                           const RaySetupView& view, ResourceHandle previousExitDepth, ResourceHandle startTiles,
                           ResourceHandle startRays) {
    const graph::ImageDesc desc{view.width, view.height, VK_FORMAT_R32_UINT};
    // Layer 0 starts every pixel at t = 0: an image of zeros stands in for an exit depth.
    const bool firstLayer = !previousExitDepth.valid();
    SetupImages images{graph.createImage("entry_face", desc),
                       graph.createImage("entry_depth", desc),
                       graph.createImage("entered_before_box", desc),
                       graph.createImage("left_before_box", desc),
                       firstLayer ? graph.createImage("ray_setup_start_depth", desc) : previousExitDepth,
                       startTiles,
                       {}};
    const SetupDispatch dispatch = setupDispatch(pipelines, brick, view, startTiles.valid());
    addClear(graph, images, firstLayer);
    if (startRays.valid() && !dispatch.idle) addArguments(graph, pipelines, dispatch, startRays, images);
    addDepth(graph, pipelines, brick, dispatch, images);
    if (brick.walkTo && !dispatch.idle) addResolve(graph, pipelines, dispatch, images);
    addFace(graph, pipelines, brick, dispatch, images);
    return {images.entryFace, images.entryDepth};
}

}  // namespace facetray::volume
