#include "job/unstructured_renderer.h"

#include <cmath>
#include <algorithm>

#include "gpu/context.h"
#include "job/frame_runner.h"
#include "volume/optical_model.h"
#include "volume/unstructured_reference.h"

namespace facetray::job {

namespace {

volume::SamplingMode samplingMode(scene::Sampling sampling) {
    switch (sampling) {
        case scene::Sampling::Constant: return volume::SamplingMode::Constant;
        case scene::Sampling::Linear: return volume::SamplingMode::Linear;
        case scene::Sampling::MeanValue: return volume::SamplingMode::MeanValue;
        case scene::Sampling::Adaptive: return volume::SamplingMode::Adaptive;
    }
    return volume::SamplingMode::Linear;
}

// Per brick: constant sampling where its cells are at most a pixel wide and cell values
// exist, the scene's mode elsewhere.
std::vector<volume::UnstructuredSampling> brickSampling(const mesh::bricks::BrickedMesh& bricked, const SceneField& field,
                                                        const volume::UnstructuredSampling& requested,
                                                        const scene::PackedCamera& camera) {
    std::vector<volume::UnstructuredSampling> sampling(bricked.bricks.size(), requested);
    if (!field.cell || requested.mode == volume::SamplingMode::Constant) return sampling;
    for (size_t b = 0; b < bricked.bricks.size(); ++b)
        if (volume::projectedCellPixels(bricked.bricks[b], camera) <= 1.0f) sampling[b].mode = volume::SamplingMode::Constant;
    return sampling;
}

std::vector<volume::BrickValues> brickValues(const mesh::bricks::BrickedMesh& bricked, const SceneField& field,
                                            const std::vector<volume::UnstructuredSampling>& sampling) {
    std::vector<volume::BrickValues> values(bricked.bricks.size());
    for (size_t b = 0; b < bricked.bricks.size(); ++b) {
        const bool constant = sampling[b].mode == volume::SamplingMode::Constant;
        const mesh::FieldData& data = constant ? *field.cell : *field.point;
        values[b] = volume::gatherBrickValues(bricked.bricks[b], data.values, data.info.location,
                                              constant ? field.cellDoi : field.pointDoi);
    }
    return values;
}

bool hasInterest(const volume::BrickValues& values) {
    return std::any_of(values.begin(), values.end(), [](const volume::VertexValue& v) { return v.y > 0.0f; });
}

// The bricks in front-to-back order, less those with DOI 0 everywhere where no boundary is
// drawn: every sample there has opacity 0 under every optical model, so they add nothing.
std::vector<uint32_t> drawnBricks(std::vector<uint32_t> order, const std::vector<volume::BrickValues>& values,
                                  const volume::MarchFrame& frame) {
    if (volume::drawsBoundary(frame)) return order;
    std::erase_if(order, [&](uint32_t b) { return !hasInterest(values[b]); });
    return order;
}

}  // namespace

float defaultUnstructuredStep(const mesh::Mesh& mesh) {
    const glm::dvec3 extent = mesh::meshBounds(mesh).extent();
    const double cellVolume = extent.x * extent.y * extent.z / std::max<uint32_t>(mesh.cellCount, 1);
    return float(0.5 * std::cbrt(cellVolume));
}

UnstructuredRenderer::UnstructuredRenderer(gpu::Context& context, const scene::Scene& scene, const mesh::Mesh& mesh,
                                           const SceneField& field, volume::SurfaceMesh surfaces)
    : context_(context),
      width_(scene.render.width),
      height_(scene.render.height),
      maxLayers_(scene.render.depth_layers),
      maxSurfaceLayers_(scene.render.surface_layers),
      bricked_(mesh::bricks::buildBricks(mesh, scene.render.max_cells_per_brick)),
      table_(scene.transfer.sampleTable()),
      frame_(volume::makeMarchFrame(scene.camera, scene.transfer, marchSettings(scene, defaultUnstructuredStep(mesh)), table_.size(),
                                    width_, height_)),
      sampling_(brickSampling(bricked_, field,
                              {samplingMode(scene.render.sampling), 2.0f * defaultUnstructuredStep(mesh)}, frame_.camera)),
      brickValues_(brickValues(bricked_, field, sampling_)),
      volumePipelines_(context),
      setupPipelines_(context),
      traversalPipelines_(context),
      checkPipeline_(context),
      frameResources_(context),
      volume_(context, bricked_, brickValues_, sampling_),
      order_(drawnBricks(volume::brickOrder(bricked_.tree, frame_.camera), brickValues_, frame_)),
      surfaces_(std::move(surfaces)),
      surfacePipelines_(context),
      deviceSurfaces_(context, surfaces_),
      color_(context, width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT),
      traversalFailures_(context, VkDeviceSize(bricked_.bricks.size()) * maxLayers_ * sizeof(uint32_t)),
      pool_(context) {
    if (!surfaces_.empty() && scene.render.mode == scene::CompositeMode::MaximumIntensity)
        throw std::runtime_error(scene.data.path + ": slices and context geometry need render.mode emission_absorption or iso_surface; "
                                 "maximum intensity has no visibility order to place them in");
    frameResources_.update(frame_, table_);
}

uint32_t UnstructuredRenderer::surfaceLayerCount() const {
    if (surfaces_.empty()) return 0;
    return surfaces_.opaque() ? 1u : maxSurfaceLayers_;
}

graph::ResourceHandle UnstructuredRenderer::addBricks(graph::FrameGraph& graph, graph::ResourceHandle accumulation,
                                                      graph::ResourceHandle interval,
                                                      graph::ResourceHandle& failures) const {
    for (uint32_t b : order_) {
        const volume::PixelRect rect = volume::projectedBoxRect(frame_.camera, width_, height_, bricked_.bricks[b].box);
        if (rect.empty()) continue;  // behind the eye or off screen
        const volume::RaySetupView view{frame_.camera, width_, height_, rect};
        graph::ResourceHandle previousExit;  // none: the first layer starts at the eye
        for (uint32_t layer = 0; layer < maxLayers_; ++layer) {
            volume::RaySetupImages entry =
                volume::addRaySetup(graph, setupPipelines_, volume_.raySetupBrick(b), view, previousExit);
            volume::TraversalImages out = volume::addUnstructuredTraversal(
                graph, traversalPipelines_, frameResources_, volume_, b, entry.entryFace, entry.entryDepth,
                accumulation, interval, width_, height_, rect);
            accumulation = out.accumulation;
            previousExit = out.exitDepth;
            failures = volume::addTraversalCheck(graph, checkPipeline_, out.exitDepth, failures, b * maxLayers_ + layer,
                                                 rect);
        }
    }
    return accumulation;
}

FrameReport UnstructuredRenderer::renderFrame(io::RgbaImage& image, bool dumpImages) {
    graph::FrameGraph graph;
    auto accumulation = graph.createImage("accumulation", {width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT});
    auto color = graph.importImage("color", color_);
    auto failures = volume::addClearTraversalFailures(graph, graph.importBuffer("traversal_failures", traversalFailures_));
    accumulation = volume::addClearAccumulation(graph, accumulation);
    const uint32_t surfaceLayers = surfaceLayerCount();
    if (surfaceLayers == 0) {
        accumulation = addBricks(graph, accumulation, volume::addClearRayInterval(graph, width_, height_), failures);
    } else {
        std::vector<volume::SurfaceLayerImages> layers;
        for (uint32_t k = 0; k < surfaceLayers; ++k)
            layers.push_back(volume::addSurfaceLayer(graph, surfacePipelines_, frameResources_, deviceSurfaces_,
                                                     frame_.camera, width_, height_,
                                                     k == 0 ? graph::ResourceHandle{} : layers[k - 1].depth));
        // The volume before each layer, then the layer; behind the last layer only where
        // the surfaces let light through (rays past an opaque one have terminated).
        const uint32_t segments = surfaces_.opaque() ? surfaceLayers : surfaceLayers + 1;
        for (uint32_t k = 0; k < segments; ++k) {
            const graph::ResourceHandle interval =
                volume::addRayInterval(graph, surfacePipelines_, k == 0 ? graph::ResourceHandle{} : layers[k - 1].depth,
                                       k < surfaceLayers ? layers[k].depth : graph::ResourceHandle{}, width_, height_);
            accumulation = addBricks(graph, accumulation, interval, failures);
            if (k < surfaceLayers)
                accumulation = volume::addSurfaceComposite(graph, surfacePipelines_, accumulation, layers[k].color,
                                                           width_, height_);
        }
    }
    volume::addFinishComposite(graph, volumePipelines_, frameResources_, accumulation, color, width_, height_);

    FrameReport report = runFrameGraph(graph, context_, pool_, color_, dumpImages, image);
    volume::reportTraversalFailures(traversalFailures_.download<uint32_t>(), maxLayers_);
    return report;
}

void UnstructuredRenderer::renderReference(io::RgbaImage& image, unsigned threads) const {
    const std::vector<volume::SurfaceLayer> layers =
        volume::renderSurfaceLayersReference(surfaces_, frame_, table_, surfaceLayerCount());
    const auto result = volume::renderUnstructuredReference(bricked_, brickValues_, frame_, table_, sampling_,
                                                            maxLayers_, threads, layers);
    copyPixels(result.image, width_, height_, image);
}

MemoryReport UnstructuredRenderer::memory() const {
    BrickCounts counts;
    for (const volume::BrickValues& values : brickValues_) ++(hasInterest(values) ? counts.unstructured : counts.empty);
    return {0, volume_.residentBytes() + deviceSurfaces_.residentBytes() + frameResources_.tableBuffer().size(), counts};
}

}  // namespace facetray::job
