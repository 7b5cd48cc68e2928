#include "volume/traversal_check_pass.h"

#include <string>

#include <glm/glm.hpp>

#include "gpu/memory.h"
#include "volume/unstructured_reference.h"

namespace facetray::volume {

namespace {

struct CheckPush {
    glm::ivec4 rect;
    uint32_t slot;
};

// depth_layer_probe.comp's parameters.
struct ProbePush {
    scene::PackedCamera camera;
    glm::vec4 boxMin, boxMax;
    glm::ivec4 rect;
    glm::uvec4 brick;
};

}  // namespace

TraversalCheckPipeline::TraversalCheckPipeline(gpu::Context& context)
    : pipeline_(context, {"traversal_check.comp",
                          {gpu::BindingType::StorageImage, gpu::BindingType::StorageBuffer,
                           gpu::BindingType::StorageImage, gpu::BindingType::StorageBuffer},
                          sizeof(CheckPush)}),
      probe_(context, {"depth_layer_probe.comp",
                       {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageImage, gpu::BindingType::StorageBuffer},
                       sizeof(ProbePush)}) {}

namespace {

graph::ResourceHandle addZeroFill(graph::FrameGraph& graph, const char* name, graph::ResourceHandle buffer) {
    graph.addPass(
        name, [&](graph::PassBuilder& b) { buffer = b.write(buffer); },
        [buffer](graph::PassContext& ctx) {
            vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(buffer).handle(), 0, VK_WHOLE_SIZE, 0);
        });
    return buffer;
}

}  // namespace

graph::ResourceHandle addClearTraversalFailures(graph::FrameGraph& graph, graph::ResourceHandle failures) {
    return addZeroFill(graph, "clear_traversal_failures", failures);
}

graph::ResourceHandle addClearDepthLayerProbes(graph::FrameGraph& graph, graph::ResourceHandle raysPastLastLayer) {
    return addZeroFill(graph, "clear_depth_layer_probes", raysPastLastLayer);
}

TraversalCheckImages addTraversalCheck(graph::FrameGraph& graph, const TraversalCheckPipeline& pipeline,
                                       graph::ResourceHandle exitDepth, graph::ResourceHandle failures, uint32_t slot,
                                       const PixelRect& rect, uint32_t width, uint32_t height) {
    TraversalCheckImages out{failures,
                             graph.createImage("next_layer_tiles", {gpu::groupCount(width, kLayerTileSize),
                                                                    gpu::groupCount(height, kLayerTileSize),
                                                                    VK_FORMAT_R32_UINT}),
                             graph.createBuffer("next_layer_rays", {sizeof(uint32_t)})};
    graph.addPass(
        "clear_next_layer_tiles",
        [&](graph::PassBuilder& b) {
            out.nextLayerTiles = b.write(out.nextLayerTiles);
            out.nextLayerRays = b.write(out.nextLayerRays);
        },
        [tiles = out.nextLayerTiles, rays = out.nextLayerRays](graph::PassContext& ctx) {
            const uint32_t none[4] = {0u, 0u, 0u, 0u};
            ctx.image(tiles).recordClear(ctx.commandBuffer(), none);
            vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(rays).handle(), 0, VK_WHOLE_SIZE, 0);
        });
    graph.addPass(
        "check_traversal",
        [&](graph::PassBuilder& b) {
            b.read(exitDepth);
            out.failures = b.modify(out.failures);
            out.nextLayerTiles = b.modify(out.nextLayerTiles);
            out.nextLayerRays = b.modify(out.nextLayerRays);
        },
        [&pipeline, exitDepth, out, slot, rect](graph::PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.image(exitDepth), ctx.buffer(out.failures),
                                              ctx.image(out.nextLayerTiles), ctx.buffer(out.nextLayerRays)};
            const CheckPush push{glm::ivec4(rect.x0, rect.y0, rect.x1, rect.y1), slot};
            pipeline.pipeline().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(rect.width(), 8),
                                         gpu::groupCount(rect.height(), 8));
        });
    return out;
}

graph::ResourceHandle addDepthLayerProbe(graph::FrameGraph& graph, const TraversalCheckPipeline& pipeline,
                                         graph::ResourceHandle entryFace, graph::ResourceHandle entryDepth,
                                         graph::ResourceHandle interval, graph::ResourceHandle raysPastLastLayer,
                                         uint32_t brick, const SetupBox& box, const scene::PackedCamera& camera,
                                         const PixelRect& rect) {
    graph.addPass(
        "depth_layer_probe",
        [&](graph::PassBuilder& b) {
            b.read(entryFace);
            b.read(entryDepth);
            b.read(interval);
            raysPastLastLayer = b.modify(raysPastLastLayer);
        },
        [&pipeline, entryFace, entryDepth, interval, raysPastLastLayer, brick, box, camera, rect](graph::PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.image(entryFace), ctx.image(entryDepth), ctx.image(interval),
                                              ctx.buffer(raysPastLastLayer)};
            const ProbePush push{camera, glm::vec4(box.lo, 0.0f), glm::vec4(box.hi, 0.0f),
                                 glm::ivec4(rect.x0, rect.y0, rect.x1, rect.y1), glm::uvec4(brick, 0u, 0u, 0u)};
            pipeline.probe().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(rect.width(), 8),
                                      gpu::groupCount(rect.height(), 8));
        });
    return raysPastLastLayer;
}

void reportTraversalFailures(std::span<const uint32_t> counters, uint32_t layers) {
    for (size_t slot = 0; slot < counters.size() / kTraversalCheckWords; ++slot) {
        const std::span<const uint32_t> words = counters.subspan(slot * kTraversalCheckWords, kTraversalCheckWords);
        if (words[0] == 0) continue;
        const uint32_t stepLimits = words[1], cuts = words[kTraversalLoopCutWord];
        const uint32_t noExit = words[0] - stepLimits - cuts;
        std::string failed = std::to_string(words[0]) + " rays (" + std::to_string(noExit) +
                             " found no exit face from a cell they are in, " + std::to_string(stepLimits) +
                             " exceeded the step limit";
        if (cuts > 0)
            failed += ", " + std::to_string(cuts) +
                      " were cut short by the GPU driver, which ended the shader's loops early (llvmpipe ends "
                      "them after 65535 iterations of all loops of 8 pixels together)";
        failed += ")";
        const std::string where = words[3] != 0
                                      ? describe(traversalFailureFromWords(words.subspan(kTraversalRecordWord, kTraversalFailureWords)))
                                      : "pixel (" + std::to_string(words[2] & 0xFFFFu) + ", " +
                                            std::to_string(words[2] >> 16) + ")";
        // The first failing slot is described; the others are counted.
        size_t otherSlots = 0, otherRays = 0;
        for (size_t later = slot + 1; later < counters.size() / kTraversalCheckWords; ++later)
            if (const uint32_t rays = counters[later * kTraversalCheckWords]; rays > 0) {
                ++otherSlots;
                otherRays += rays;
            }
        const std::string others = otherSlots == 0 ? std::string()
                                                   : "; " + std::to_string(otherRays) + " more rays failed in " +
                                                         std::to_string(otherSlots) + " more bricks and layers";
        throw TraversalError("the traversal of brick " + std::to_string(slot / layers) + ", depth layer " +
                             std::to_string(slot % layers) + " failed for " + failed + ", one at " + where + others);
    }
}

}  // namespace facetray::volume
