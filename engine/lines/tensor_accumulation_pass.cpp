#include "lines/tensor_accumulation_pass.h"

#include <algorithm>
#include <span>
#include <vector>

#include "gpu/context.h"
#include "lines/tensor_accumulation.h"

namespace facetray::lines {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

TensorAccumulationPipelines::TensorAccumulationPipelines(gpu::Context& context)
    : accumulate_(context, {"lines_accumulate.comp", {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer},
                            4 * sizeof(uint32_t)}),
      resolve_(context, {"lines_resolve.comp",
                         {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                          gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage},
                         3 * sizeof(uint32_t)}),
      blend_(context, {"lines_blend_tensor.comp", std::vector<gpu::BindingType>(3, gpu::BindingType::StorageImage),
                       5 * sizeof(float)}) {}

SegmentBuffer::SegmentBuffer(gpu::Context& context, const std::vector<WeightedSegment>& segments)
    // An empty plot still binds a buffer.
    : buffer_(context, std::max<size_t>(1, segments.size()) * sizeof(WeightedSegment)), count_(uint32_t(segments.size())) {
    if (!segments.empty()) buffer_.upload<WeightedSegment>(segments);
}

TensorHandles addTensorAccumulation(FrameGraph& graph, const TensorAccumulationPipelines& pipelines,
                                    const SegmentBuffer& segments, uint32_t width, uint32_t height, bool directions) {
    const uint32_t stride = directions ? kTensorSumsWithDirections : kTensorSumsPerPixel;
    ResourceHandle sums = graph.createBuffer("tensor_sums", {VkDeviceSize(width) * height * stride * sizeof(int32_t)});
    ResourceHandle maxCount = graph.createBuffer("max_count", {sizeof(uint32_t)});
    graph.addPass(
        "clear_tensor_sums",
        [&](PassBuilder& b) {
            sums = b.write(sums);
            maxCount = b.write(maxCount);
        },
        [sums, maxCount](PassContext& ctx) {
            vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(sums).handle(), 0, VK_WHOLE_SIZE, 0);
            vkCmdFillBuffer(ctx.commandBuffer(), ctx.buffer(maxCount).handle(), 0, VK_WHOLE_SIZE, 0);
        });
    graph.addPass(
        "accumulate_tensor", [&](PassBuilder& b) { sums = b.modify(sums); },
        [&pipelines, &segments, sums, width, height, stride](PassContext& ctx) {
            if (segments.count() == 0) return;
            gpu::BoundResource resources[] = {segments.buffer(), ctx.buffer(sums)};
            const uint32_t params[4] = {width, height, segments.count(), stride};
            pipelines.accumulate().dispatch(ctx.commandBuffer(), resources, params, gpu::groupCount(segments.count(), 16));
        });
    ResourceHandle context = graph.createImage("tensor", {width, height, VK_FORMAT_R32G32B32A32_SFLOAT});
    ResourceHandle focus = graph.createImage("focus_tensor", {width, height, VK_FORMAT_R32G32B32A32_SFLOAT});
    ResourceHandle doi = graph.createImage("doi_sums", {width, height, VK_FORMAT_R32G32B32A32_SFLOAT});
    graph.addPass(
        "resolve_tensor",
        [&](PassBuilder& b) {
            b.read(sums);
            context = b.write(context);
            focus = b.write(focus);
            doi = b.write(doi);
            maxCount = b.modify(maxCount);
        },
        [&pipelines, sums, context, focus, doi, maxCount, width, height, stride](PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.buffer(sums), ctx.image(context), ctx.image(focus), ctx.buffer(maxCount),
                                              ctx.image(doi)};
            const uint32_t params[3] = {width, height, stride};
            pipelines.resolve().dispatch(ctx.commandBuffer(), resources, params, gpu::groupCount(width, 8),
                                         gpu::groupCount(height, 8));
        });
    return {context, focus, doi, maxCount, sums};
}

ResourceHandle addTensorBlend(FrameGraph& graph, const TensorAccumulationPipelines& pipelines, const TensorHandles& tensors,
                              uint32_t width, uint32_t height, float bContext, float bFocus) {
    ResourceHandle blended = graph.createImage("blended_tensor", {width, height, VK_FORMAT_R32G32B32A32_SFLOAT});
    graph.addPass(
        "blend_tensors",
        [&](PassBuilder& b) {
            b.read(tensors.context);
            b.read(tensors.focus);
            blended = b.write(blended);
        },
        [&pipelines, tensors, blended, width, height, bContext, bFocus](PassContext& ctx) {
            gpu::BoundResource resources[] = {ctx.image(tensors.context), ctx.image(tensors.focus), ctx.image(blended)};
            struct {
                int32_t width, height;
                float bContext, bFocus, norm;
            } push{int32_t(width), int32_t(height), bContext, bFocus, 1.0f / (bContext + bFocus)};
            pipelines.blend().dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(width, 8),
                                       gpu::groupCount(height, 8));
        });
    return blended;
}

}  // namespace facetray::lines
