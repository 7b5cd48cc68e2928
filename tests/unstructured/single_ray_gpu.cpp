#include "unstructured/single_ray_gpu.h"

#include <cstring>
#include <span>

#include "graph/frame_graph.h"
#include "volume/structured_march_pass.h"
#include "volume/traversal_check_pass.h"
#include "volume/unstructured_traversal_pass.h"

namespace facetray::unstructured_test {

namespace {

template <typename T>
gpu::Image pixelImage(gpu::Context& context, VkFormat format, const T& texel) {
    gpu::Image image(context, 1, 1, format);
    image.upload(std::as_bytes(std::span(&texel, 1)));
    return image;
}

}  // namespace

volume::MarchFrame singleRayFrame(const volume::MarchFrame& frame, const scene::Ray& ray) {
    volume::MarchFrame single = frame;
    // cameraRay: origin eye + (corner + 0.5 dx + 0.5 dy) = eye, direction forward.
    single.camera = {glm::vec4(ray.origin, 1.0f), glm::vec4(ray.direction, 0.0f), glm::vec4(0.0f), glm::vec4(0.0f),
                     glm::vec4(0.0f)};
    single.mode_table_size.z = 1;
    single.mode_table_size.w = 1;
    return single;
}

GpuRayResult gpuTraverseRay(gpu::Context& context, const mesh::bricks::Brick& brick, const volume::BrickValues& values,
                            const volume::UnstructuredSampling& sampling, const FrameSetup& setup, const scene::Ray& ray,
                            uint32_t entryFace, uint32_t entryDepth, glm::vec4 accumulation, glm::vec2 interval,
                            uint32_t loopRunsPerRay, uint32_t dispatches) {
    mesh::bricks::BrickedMesh one;
    one.bricks.push_back(brick);
    volume::UnstructuredVolume device(context, one, {values}, sampling);
    volume::UnstructuredPipelines pipelines(context);
    volume::TraversalCheckPipeline checkPipeline(context);
    volume::VolumeFrameResources frame(context);
    frame.update(singleRayFrame(setup.frame, ray), setup.table);
    gpu::Image faceImage = pixelImage(context, VK_FORMAT_R32_UINT, entryFace);
    gpu::Image depthImage = pixelImage(context, VK_FORMAT_R32_UINT, entryDepth);
    gpu::Image accumulationImage = pixelImage(context, VK_FORMAT_R32G32B32A32_SFLOAT, accumulation);
    gpu::Image intervalImage = pixelImage(context, VK_FORMAT_R32G32_SFLOAT, interval);
    gpu::Buffer checkBuffer(context, volume::kTraversalCheckWords * sizeof(uint32_t));
    const volume::TraversalResumeBuffer resume(context, 1, 1, 1,
                                               loopRunsPerRay ? loopRunsPerRay : volume::deviceRayBudget(context));
    GpuRayResult result{};
    {
        graph::FrameGraph graph;
        const volume::PixelRect rect = volume::wholeImage(1, 1);
        const graph::ResourceHandle failures =
            volume::addClearTraversalFailures(graph, graph.importBuffer("traversal_failures", checkBuffer));
        const graph::ResourceHandle waiting =
            volume::addClearTraversalResume(graph, graph.importBuffer("traversal_resume", resume.buffer()), resume);
        const volume::TraversalImages out = volume::addUnstructuredTraversal(
            graph, pipelines, frame, device, 0, graph.importImage("entry_face", faceImage),
            graph.importImage("entry_depth", depthImage), graph.importImage("accumulation", accumulationImage),
            graph.importImage("ray_interval", intervalImage), {failures, 0}, {waiting, &resume, dispatches}, 1, 1, rect);
        graph.markOutput(volume::addTraversalCheck(graph, checkPipeline, out.exitDepth, out.failures, 0, rect, 1, 1).failures);
        graph.markOutput(out.accumulation);
        graph.markOutput(out.exitDepth);
        graph::ResourcePool pool(context);
        graph::ExecuteOptions options;
        options.dumpImages = true;
        for (const graph::DumpedImage& d : graph.execute(context, pool, options).dumps)
            if (d.resource == "exit_depth") std::memcpy(&result.exitDepth, d.texels.data(), sizeof(uint32_t));
    }
    std::memcpy(&result.accumulation, accumulationImage.download().data(), sizeof(glm::vec4));
    result.check = checkBuffer.download<uint32_t>();
    return result;
}

}  // namespace facetray::unstructured_test
