#include "job/frame_runner.h"

#include <chrono>
#include <cstring>

namespace facetray::job {

void copyPixels(const std::vector<glm::vec4>& pixels, uint32_t width, uint32_t height, io::RgbaImage& image) {
    image.width = width;
    image.height = height;
    image.pixels.resize(pixels.size() * 4);
    std::memcpy(image.pixels.data(), pixels.data(), image.pixels.size() * sizeof(float));
}

FrameReport runFrameGraph(graph::FrameGraph& graph, gpu::Context& context, graph::ResourcePool& pool,
                          const gpu::Image& color, bool dumpImages, io::RgbaImage& image) {
    FrameReport report;
    const auto start = std::chrono::steady_clock::now();
    graph::ExecuteResult result = graph.execute(context, pool, {.timestamps = true, .dumpImages = dumpImages});
    report.frameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    report.passes = std::move(result.passes);
    report.dumps = std::move(result.dumps);

    const std::vector<std::byte> texels = color.download();
    image.width = color.width();
    image.height = color.height();
    image.pixels.resize(size_t(image.width) * image.height * 4);
    std::memcpy(image.pixels.data(), texels.data(), image.pixels.size() * sizeof(float));
    return report;
}

}  // namespace facetray::job
