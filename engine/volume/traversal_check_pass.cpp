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
        const uint32_t* words = &counters[slot * kTraversalCheckWords];
        if (words[0] == 0) continue;
        const uint32_t stepLimits = words[1], noExit = words[0] - words[1];
        throw TraversalError("the traversal of brick " + std::to_string(slot / layers) + ", depth layer " +
                             std::to_string(slot % layers) + " failed for " + std::to_string(words[0]) + " rays (" +
                             std::to_string(noExit) + " found no exit face from a cell they are in, " +
                             std::to_string(stepLimits) + " exceeded the step limit: a corrupt TSFSL array), one at pixel (" +
                             std::to_string(words[2] & 0xFFFFu) + ", " + std::to_string(words[2] >> 16) + ")");
    }
}

}  // namespace facetray::volume
