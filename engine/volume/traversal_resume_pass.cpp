#include "volume/traversal_resume_pass.h"


namespace facetray::volume {

namespace {

TraversalResumeLayout layoutFor(uint32_t pixels, uint32_t slots, uint32_t loopRunsPerRay) {
    TraversalResumeLayout layout;
    // Without a budget no ray waits: one record per slot, no lists or states.
    layout.recordsPerSlot = loopRunsPerRay == 0 ? 1 : kMaxTraversalDispatches;
    layout.listWord = slots * layout.recordsPerSlot * kResumeRecordWords;
    layout.listCapacity = loopRunsPerRay == 0 ? 0 : pixels;
    layout.stateWord = layout.listWord + 2 * layout.listCapacity;
    return layout;
}

}  // namespace

TraversalResumeBuffer::TraversalResumeBuffer(gpu::Context& context, uint32_t width, uint32_t height, uint32_t slots,
                                             uint32_t loopRunsPerRay)
    : loopRunsPerRay_(loopRunsPerRay),
      layout_(layoutFor(width * height, slots, loopRunsPerRay)),
      buffer_(context,
              (VkDeviceSize(layout_.stateWord) + VkDeviceSize(kResumeStateWords) * layout_.listCapacity) * sizeof(uint32_t),
              VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT) {}

std::vector<uint32_t> TraversalResumeBuffer::records() const {
    std::vector<uint32_t> words(layout_.listWord);
    buffer_.download(words.data(), words.size() * sizeof(uint32_t));
    return words;
}

uint32_t deviceRayBudget(const gpu::Context& context) {
    return context.driverId() == VK_DRIVER_ID_MESA_LLVMPIPE ? loopLimitedRayBudget(context.subgroupSize()) : 0;
}

graph::ResourceHandle addClearTraversalResume(graph::FrameGraph& graph, graph::ResourceHandle resume,
                                              const TraversalResumeBuffer& buffer) {
    graph.addPass(
        "clear_traversal_resume", [&](graph::PassBuilder& b) { resume = b.write(resume); },
        [resume, bytes = VkDeviceSize(buffer.layout().listWord) * sizeof(uint32_t)](graph::PassContext& ctx) {
            vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(resume).handle(), 0, bytes, 0);
        });
    return resume;
}

}  // namespace facetray::volume
