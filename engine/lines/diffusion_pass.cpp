#include "lines/diffusion_pass.h"

#include <vector>

#include "lines/tensor_pyramid.h"

namespace facetray::lines {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

namespace {

void recordComputeBarrier(VkCommandBuffer cmd) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

struct StepParams {
    int32_t width, height;
    float dt, contrast;  // the probe reads `dt` as its zero factor
};

// lines_diffuse.comp steps a run of 4 pixels along x per invocation, the probe one pixel;
// both have 8 x 8 invocations per group.
constexpr uint32_t kDiffusionRun = 4;

// Runs `iterations` dispatches of `pipeline` from image a into b and back, starting in a
// (an even count ends in a); `run` pixels along x per invocation.
void pingPong(VkCommandBuffer cmd, const gpu::ComputePipeline& pipeline, const gpu::Image& D, const gpu::Image& a,
              const gpu::Image& b, const StepParams& params, uint32_t iterations, uint32_t run) {
    const gpu::Image* images[2] = {&a, &b};
    for (uint32_t i = 0; i < iterations; ++i) {
        recordComputeBarrier(cmd);
        gpu::BoundResource resources[] = {D, *images[i % 2], *images[(i + 1) % 2]};
        pipeline.dispatch(cmd, resources, &params, gpu::groupCount(uint32_t(params.width), 8 * run),
                          gpu::groupCount(uint32_t(params.height), 8));
    }
}

}  // namespace

DiffusionPipelines::DiffusionPipelines(gpu::Context& context)
    : noise_(context, {"lines_noise.comp", {gpu::BindingType::StorageImage}, 4 * sizeof(uint32_t)}),
      step_(context,
            {"lines_diffuse.comp", std::vector<gpu::BindingType>(3, gpu::BindingType::StorageImage), sizeof(StepParams)}),
      bandwidth_(context, {"lines_bandwidth.comp", std::vector<gpu::BindingType>(3, gpu::BindingType::StorageImage),
                           sizeof(StepParams)}) {}

ResourceHandle addDiffusion(FrameGraph& graph, const DiffusionPipelines& pipelines, ResourceHandle diffusionTensor,
                            uint32_t width, uint32_t height, uint32_t level, const DiffusionParams& params,
                            const std::string& subset) {
    checkDiffusionParams(params);
    ResourceHandle noise = graph.createImage(levelName(subset + "noise", level), {width, height, VK_FORMAT_R32_SFLOAT});
    ResourceHandle scratch = graph.createImage(levelName(subset + "noise_scratch", level), {width, height, VK_FORMAT_R32_SFLOAT});
    graph.addPass(
        "diffuse_noise",
        [&](PassBuilder& b) {
            b.read(diffusionTensor);
            noise = b.write(noise);
            scratch = b.write(scratch);
        },
        [&pipelines, diffusionTensor, noise, scratch, width, height, level, params](PassContext& ctx) {
            const VkCommandBuffer cmd = ctx.commandBuffer();
            // Start where the last step lands in `noise`.
            const bool odd = params.iterations % 2 == 1;
            const gpu::Image& first = odd ? ctx.image(scratch) : ctx.image(noise);
            const gpu::Image& second = odd ? ctx.image(noise) : ctx.image(scratch);
            gpu::BoundResource noiseTarget[] = {first};
            const uint32_t noiseParams[4] = {width, height, level, params.seed};
            pipelines.noise().dispatch(cmd, noiseTarget, noiseParams, gpu::groupCount(width, 8), gpu::groupCount(height, 8));
            const StepParams step{int32_t(width), int32_t(height), params.dt, params.contrast};
            pingPong(cmd, pipelines.step(), ctx.image(diffusionTensor), first, second, step, params.iterations, kDiffusionRun);
        });
    return noise;
}

void addDiffusionBandwidthProbe(FrameGraph& graph, const DiffusionPipelines& pipelines, ResourceHandle diffusionTensor,
                                uint32_t width, uint32_t height, uint32_t iterations) {
    ResourceHandle a = graph.createImage("bandwidth_a", {width, height, VK_FORMAT_R32_SFLOAT});
    ResourceHandle b = graph.createImage("bandwidth_b", {width, height, VK_FORMAT_R32_SFLOAT});
    graph.addPass(
        "diffusion_bandwidth",
        [&](PassBuilder& builder) {
            builder.read(diffusionTensor);
            a = builder.write(a);
            b = builder.write(b);
            builder.sideEffect();
        },
        [&pipelines, diffusionTensor, a, b, width, height, iterations](PassContext& ctx) {
            const float zero[4] = {0, 0, 0, 0};
            ctx.image(a).recordClear(ctx.commandBuffer(), zero);
            const StepParams params{int32_t(width), int32_t(height), 0.0f, 0.0f};
            pingPong(ctx.commandBuffer(), pipelines.bandwidth(), ctx.image(diffusionTensor), ctx.image(a), ctx.image(b), params,
                     iterations, 1);
        });
}

}  // namespace facetray::lines
