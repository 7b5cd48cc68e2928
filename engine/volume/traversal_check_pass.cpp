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

}  // namespace

TraversalCheckPipeline::TraversalCheckPipeline(gpu::Context& context)
    : pipeline_(context, {"traversal_check.comp", {gpu::BindingType::StorageImage, gpu::BindingType::StorageBuffer},
                          sizeof(CheckPush)}) {}

graph::ResourceHandle addClearTraversalFailures(graph::FrameGraph& graph, graph::ResourceHandle failures) {
    graph.addPass(
        "clear_traversal_failures", [&](graph::PassBuilder& b) { failures = b.write(failures); },
        [failures](graph::PassContext& ctx) {
            vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(failures).handle(), 0, VK_WHOLE_SIZE, 0);
        });
    return failures;
}

graph::ResourceHandle addTraversalCheck(graph::FrameGraph& graph, const TraversalCheckPipeline& pipeline,
                                        graph::ResourceHandle exitDepth, graph::ResourceHandle failures, uint32_t slot,
                                        const PixelRect& rect) {
    graph.addPass(
        "check_traversal",
        [&](graph::PassBuilder& b) {
            b.read(exitDepth);
            failures = b.modify(failures);
        },
        [&pipeline, exitDepth, failures, slot, rect](graph::PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.image(exitDepth), ctx.buffer(failures)};
            const CheckPush push{glm::ivec4(rect.x0, rect.y0, rect.x1, rect.y1), slot};
            pipeline.pipeline().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(rect.width(), 8),
                                         gpu::groupCount(rect.height(), 8));
        });
    return failures;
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
