#include "job/structured_renderer.h"

#include <algorithm>
#include <stdexcept>

#include "gpu/context.h"
#include "job/frame_runner.h"

namespace facetray::job {

float defaultGridStep(const volume::ScalarGrid& grid) {
    return 0.5f * std::min({grid.spacing.x, grid.spacing.y, grid.spacing.z});
}

void checkGridOptics(const scene::Scene& scene) {
    if (scene.render.boundary.style != scene::BoundaryStyle::None)
        throw std::runtime_error(scene.data.path + ": render.boundary draws a mesh boundary, and a regular volume has none");
}

StructuredRenderer::StructuredRenderer(gpu::Context& context, const scene::Scene& scene, volume::ScalarGrid grid,
                                       size_t maxBrickVoxels)
    : context_(context),
      width_(scene.render.width),
      height_(scene.render.height),
      grid_(std::move(grid)),
      pipelines_(context),
      frameResources_(context),
      volume_(context, grid_, maxBrickVoxels),
      table_(scene.transfer.sampleTable()),
      color_(context, width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT),
      pool_(context) {
    frame_ = volume::makeMarchFrame(scene.camera, scene.transfer, marchSettings(scene, defaultGridStep(grid_)), table_.size(), width_, height_);
    frameResources_.update(frame_, table_);
    volume_.updateOccupancy(frame_, table_);
    order_ = volume::frontToBack(volume_.bricks(), scene.camera);
}

void StructuredRenderer::setCamera(const scene::Camera& camera) {
    camera.validate();
    frame_.camera = camera.packed(width_, height_);
    frameResources_.update(frame_, table_);
    order_ = volume::frontToBack(volume_.bricks(), camera);
}

void StructuredRenderer::setOptics(const scene::Scene& scene) {
    checkGridOptics(scene);
    table_ = scene.transfer.sampleTable();
    frame_ = withOptics(frame_, scene, table_.size());
    frameResources_.update(frame_, table_);
    volume_.updateOccupancy(frame_, table_);
}

FrameReport StructuredRenderer::renderFrame(io::RgbaImage& image, bool dumpImages) {
    graph::FrameGraph graph;
    auto accumulation = graph.createImage("accumulation", {width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT});
    auto color = graph.importImage("color", color_);
    accumulation = volume::addClearAccumulation(graph, accumulation);
    accumulation = volume::addStructuredMarch(graph, pipelines_, frameResources_, volume_, order_, accumulation, width_, height_);
    volume::addFinishComposite(graph, pipelines_, frameResources_, accumulation, color, width_, height_);

    return runFrameGraph(graph, context_, pool_, color_, dumpImages, image);
}

void StructuredRenderer::renderReference(io::RgbaImage& image, unsigned threads) const {
    volume::AccumulationImage accumulation(width_, height_);
    for (uint32_t b : order_) {
        const volume::GridBrick& brick = volume_.bricks()[b];
        volume::marchBrick(frame_, brick.params, volume::brickVoxels(grid_, brick), table_, accumulation, threads);
    }
    copyPixels(volume::finishImage(frame_, table_, accumulation), width_, height_, image);
}

MemoryReport StructuredRenderer::memory() const {
    return {0, volume_.residentBytes() + frameResources_.table().buffer().size(), {0, uint32_t(volume_.bricks().size()), 0}};
}

}  // namespace facetray::job
