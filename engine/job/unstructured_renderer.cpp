#include "job/unstructured_renderer.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "gpu/context.h"
#include "job/frame_runner.h"
#include "mesh/point_interpolation.h"
#include "volume/empty_space.h"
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

// What render.quality changes: the rendered size, the depth layers and the sampling.
uint32_t renderedSide(uint32_t outputSide, scene::Quality quality) {
    return quality == scene::Quality::Low ? std::max(1u, outputSide / 2) : outputSide;
}

uint32_t depthLayers(uint32_t sceneLayers, scene::Quality quality) {
    return quality == scene::Quality::Low ? 1u : sceneLayers;
}

volume::UnstructuredSampling requestedSampling(scene::Sampling sampling, scene::Quality quality, float defaultStep) {
    const bool linear = quality == scene::Quality::Low && sampling != scene::Sampling::Constant;
    return {linear ? volume::SamplingMode::Linear : samplingMode(sampling), 2.0f * defaultStep};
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

// Per brick, (scalar, DOI) per local cell: the cell field and DOI where they exist, cell
// means of the point values otherwise.
std::vector<volume::BrickValues> brickCellValues(const mesh::Mesh& mesh, const mesh::bricks::BrickedMesh& bricked,
                                                 const SceneField& field) {
    const bool cellData = field.cell && (!field.cellDoi.empty() || field.pointDoi.empty());
    std::vector<float> scalar, doi;
    if (cellData) {
        scalar = field.cell->values;
        doi = field.cellDoi;
    } else {
        scalar = mesh::pointToCellMean(mesh, field.point->values);
        if (!field.pointDoi.empty()) doi = mesh::pointToCellMean(mesh, field.pointDoi);
    }
    return volume::gatherBrickValues(bricked, scalar, mesh::FieldLocation::Cell, doi);
}

}  // namespace

float defaultUnstructuredStep(const mesh::Mesh& mesh) { return defaultUnstructuredStep(mesh::meshBounds(mesh), mesh.cellCount); }

float defaultUnstructuredStep(const mesh::Bounds& bounds, uint64_t cellCount) {
    const glm::dvec3 extent = bounds.extent();
    const double cellVolume = extent.x * extent.y * extent.z / double(std::max<uint64_t>(cellCount, 1));
    return float(0.5 * std::cbrt(cellVolume));
}

UnstructuredRenderer::UnstructuredRenderer(gpu::Context& context, const scene::Scene& scene,
                                           std::shared_ptr<const mesh::Mesh> mesh, SceneField field,
                                           volume::SurfaceMesh surfaces)
    : UnstructuredRenderer(context, scene, mesh, mesh::bricks::buildBricks(*mesh, scene.render.max_cells_per_brick),
                           std::move(field),
                           defaultUnstructuredStep(*mesh), std::move(surfaces)) {}

UnstructuredRenderer::UnstructuredRenderer(gpu::Context& context, const scene::Scene& scene,
                                           std::shared_ptr<const mesh::Mesh> mesh,
                                           mesh::bricks::BrickedMesh bricked, SceneField field,
                                           float defaultStep, volume::SurfaceMesh surfaces)
    : context_(context),
      mesh_(std::move(mesh)),
      outWidth_(scene.render.width),
      outHeight_(scene.render.height),
      width_(renderedSide(outWidth_, scene.render.quality)),
      height_(renderedSide(outHeight_, scene.render.quality)),
      maxLayers_(depthLayers(scene.render.depth_layers, scene.render.quality)),
      quality_(scene.render.quality),
      sceneSampling_(scene.render.sampling),
      sceneLayers_(scene.render.depth_layers),
      defaultStep_(defaultStep),
      camera_(scene.camera),
      maxSurfaceLayers_(scene.render.surface_layers),
      tint_(scene.render.tint_resampled),
      bricked_(std::move(bricked)),
      table_(scene.transfer.sampleTable()),
      frame_(volume::makeMarchFrame(scene.camera, scene.transfer, marchSettings(scene, defaultStep), table_.size(),
                                    width_, height_)),
      requested_(requestedSampling(scene.render.sampling, scene.render.quality, defaultStep)),
      scalarRange_(scene.transfer.s_min, scene.transfer.s_max),
      volumePipelines_(context),
      setupPipelines_(context),
      traversalPipelines_(context),
      resampledPipeline_(context),
      checkPipeline_(context),
      frameResources_(context),
      bricks_(context, bricked_, volume::cellShapes(*mesh_),
              {uint64_t(scene.render.gpu_budget_mib * 1048576.0), volume::drawsBoundary(frame_),
               scene.render.resample_scale, scene.render.all_resampled}),
      surfaces_(std::move(surfaces)),
      surfacePipelines_(context),
      deviceSurfaces_(context, surfaces_),
      accumulation_(context, width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT),
      color_(context, width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT),
      // Slots for the high-quality depth layers, so that setQuality keeps the buffer.
      traversalFailures_(context, VkDeviceSize(bricked_.bricks.size()) * sceneLayers_ * volume::kTraversalCheckWords *
                                              sizeof(uint32_t)),
      raysPastLastLayer_(context, VkDeviceSize(bricked_.bricks.size()) * sizeof(uint32_t)),
      // For the full output size, so that setQuality keeps it too.
      traversalResume_(context, outWidth_, outHeight_, uint32_t(bricked_.bricks.size()) * sceneLayers_,
                       volume::deviceRayBudget(context)),
      // Without a budget (drivers without a loop limit) no ray waits: one dispatch each.
      dispatches_(uint32_t(bricked_.bricks.size()) * sceneLayers_,
                  traversalResume_.loopRunsPerRay() ? volume::kInitialTraversalDispatches : 1),
      pool_(context) {
    checkOptics(scene);
    frameResources_.update(frame_, table_);
    try {
        setField(std::move(field));
    } catch (const volume::BudgetError& e) {
        const std::string sceneName = scene.file.empty() ? std::string("the scene") : scene.file.string();
        throw volume::BudgetError(sceneName + ": render.gpu_budget_mib (or --gpu-budget): " + e.what());
    }
}

void UnstructuredRenderer::checkOptics(const scene::Scene& scene) const {
    if (!surfaces_.empty() && scene.render.mode == scene::CompositeMode::MaximumIntensity)
        throw std::runtime_error(scene.data.path + ": slices and context geometry need render.mode emission_absorption or "
                                 "iso_surface; maximum intensity has no visibility order to place them in");
}

void UnstructuredRenderer::setField(SceneField field) {
    field_ = std::move(field);
    cellValues_ = brickCellValues(*mesh_, bricked_, field_);
    useSampling(brickSampling(bricked_, field_, requested_, frame_.camera));
}

void UnstructuredRenderer::setCamera(const scene::Camera& camera) {
    camera.validate();
    camera_ = camera;
    frame_.camera = camera.packed(width_, height_);
    frameResources_.update(frame_, table_);
    std::vector<volume::UnstructuredSampling> sampling = brickSampling(bricked_, field_, requested_, frame_.camera);
    const bool changed = !std::equal(sampling.begin(), sampling.end(), sampling_.begin(), [](const auto& a, const auto& b) {
        return a.mode == b.mode;
    });
    if (changed) useSampling(std::move(sampling));
    else orderBricks();
}

void UnstructuredRenderer::setOptics(const scene::Scene& scene) {
    checkOptics(scene);
    table_ = scene.transfer.sampleTable();
    frame_ = withOptics(frame_, scene, table_.size());
    frameResources_.update(frame_, table_);
    const glm::vec2 range(scene.transfer.s_min, scene.transfer.s_max);
    const bool drawBoundary = volume::drawsBoundary(frame_);
    if (range == scalarRange_ && drawBoundary == bricks_.drawsBoundary() && hiddenByTransferFunction() == hidden_) {
        bricks_.updateOccupancy(&frame_, table_);
        orderBricks();
        return;
    }
    scalarRange_ = range;
    bricks_.setDrawBoundary(drawBoundary);
    classifyBricks();
}

void UnstructuredRenderer::setQuality(scene::Quality quality) {
    if (quality == quality_) return;
    quality_ = quality;
    width_ = renderedSide(outWidth_, quality);
    height_ = renderedSide(outHeight_, quality);
    maxLayers_ = depthLayers(sceneLayers_, quality);
    requested_ = requestedSampling(sceneSampling_, quality, defaultStep_);
    accumulation_ = gpu::Image(context_, width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT);
    color_ = gpu::Image(context_, width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT);
    frame_.camera = camera_.packed(width_, height_);
    frame_.mode_table_size.z = width_;
    frame_.mode_table_size.w = height_;
    frameResources_.update(frame_, table_);
    useSampling(brickSampling(bricked_, field_, requested_, frame_.camera));
}

void UnstructuredRenderer::useSampling(std::vector<volume::UnstructuredSampling> sampling) {
    sampling_ = std::move(sampling);
    brickValues_ = brickValues(bricked_, field_, sampling_);
    valueRanges_.clear();
    for (const volume::BrickValues& values : brickValues_) valueRanges_.push_back(volume::scalarRange(values));
    classifyBricks();
}

void UnstructuredRenderer::classifyBricks() {
    hidden_ = hiddenByTransferFunction();
    bricks_.classify({brickValues_, sampling_, cellValues_, scalarRange_, &frame_, table_, hidden_});
    orderBricks();
}

std::vector<bool> UnstructuredRenderer::hiddenByTransferFunction() const {
    std::vector<bool> hidden(bricked_.bricks.size(), false);
    if (bricks_.budgetBytes() == 0) return hidden;
    // Whether a brick is of tetrahedra only is known once it is resident: here none counts as such.
    for (uint32_t b = 0; b < hidden.size(); ++b) hidden[b] = !cellsMayBeVisible(b, false);
    return hidden;
}

void UnstructuredRenderer::orderBricks() {
    order_.clear();
    for (uint32_t b : volume::brickOrder(bricked_.tree, frame_.camera))
        if (bricks_.drawn(b) && mayBeVisible(b)) order_.push_back(b);
}

bool UnstructuredRenderer::mayBeVisible(uint32_t brick) const {
    const volume::BrickKind kind = bricks_.kind(brick);
    // Resampled voxels whose macro cells are all empty (occupancy, empty_space.h) add nothing
    // where no boundary is drawn; an empty brick is drawn only for its boundary.
    if (kind == volume::BrickKind::Structured)
        return volume::drawsBoundary(frame_) || volume::anyMacroCellMayBeVisible(bricks_.occupancyWords(brick));
    if (kind != volume::BrickKind::Unstructured) return true;
    return cellsMayBeVisible(brick, bricks_.unstructured().hasOnlyTetrahedra(brick));
}

bool UnstructuredRenderer::cellsMayBeVisible(uint32_t brick, bool tetrahedra) const {
    const volume::SamplingMode mode = sampling_[brick].mode;
    const bool inRange = mode == volume::SamplingMode::Constant || mode == volume::SamplingMode::Linear || tetrahedra;
    return volume::unstructuredBrickMayBeVisible(valueRanges_[brick], inRange, frame_, table_);
}

uint32_t UnstructuredRenderer::surfaceLayerCount() const {
    if (surfaces_.empty()) return 0;
    return surfaces_.opaque() ? 1u : maxSurfaceLayers_;
}

UnstructuredRenderer::TraversalBuffers UnstructuredRenderer::importTraversalBuffers(graph::FrameGraph& graph,
                                                                                  bool clear) const {
    TraversalBuffers buffers{graph.importBuffer("traversal_failures", traversalFailures_),
                             graph.importBuffer("traversal_resume", traversalResume_.buffer()),
                             graph.importBuffer("rays_past_last_layer", raysPastLastLayer_)};
    if (clear) {
        buffers.failures = volume::addClearTraversalFailures(graph, buffers.failures);
        buffers.resume = volume::addClearTraversalResume(graph, buffers.resume, traversalResume_);
        buffers.raysPastLastLayer = volume::addClearDepthLayerProbes(graph, buffers.raysPastLastLayer);
    }
    return buffers;
}

graph::ResourceHandle UnstructuredRenderer::addBricks(graph::FrameGraph& graph, graph::ResourceHandle accumulation,
                                                      graph::ResourceHandle interval, TraversalBuffers& traversal,
                                                      size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
        const uint32_t b = order_[i];
        const volume::PixelRect rect = volume::projectedBoxRect(frame_.camera, width_, height_, bricked_.bricks[b].box);
        if (rect.empty()) continue;  // behind the eye or off screen
        const volume::RaySetupView view{frame_.camera, width_, height_, rect, 0,
                                        volume::largestFacePixels(bricked_.bricks[b], frame_.camera)};
        graph::ResourceHandle previousExit, previousTiles, previousRays;  // none: the first layer starts at the eye
        const volume::BrickKind kind = bricks_.kind(b);
        for (uint32_t layer = 0; layer < maxLayers_; ++layer) {
            if (kind != volume::BrickKind::Unstructured) {
                const volume::ResampledLayer out = volume::addResampledLayer(
                    graph, setupPipelines_, resampledPipeline_, frameResources_, bricks_.shell(b), bricks_.voxels(b),
                    bricks_.occupancy(b), bricks_.params(b, tint_ && kind == volume::BrickKind::Structured), view,
                    previousExit, interval, accumulation);
                accumulation = out.accumulation;
                previousExit = out.nextStart;
                continue;
            }
            const volume::UnstructuredVolume& volume = bricks_.unstructured();
            const volume::RaySetupImages entry =
                volume::addRaySetup(graph, setupPipelines_, volume.raySetupBrick(b), view, previousExit, previousTiles,
                                    previousRays);
            const uint32_t slot = b * maxLayers_ + layer;
            const volume::TraversalImages out =
                volume::addUnstructuredTraversal(graph, traversalPipelines_, frameResources_, volume, b, entry.entryFace,
                                                 entry.entryDepth, accumulation, interval, {traversal.failures, slot},
                                                 {traversal.resume, &traversalResume_, dispatches_[slot]}, width_,
                                                 height_, rect);
            accumulation = out.accumulation;
            previousExit = out.exitDepth;
            traversal.resume = out.resume;
            const volume::TraversalCheckImages checked = volume::addTraversalCheck(
                graph, checkPipeline_, out.exitDepth, out.failures, slot, rect, width_, height_);
            traversal.failures = checked.failures;
            previousTiles = checked.nextLayerTiles;
            previousRays = checked.nextLayerRays;
        }
        if (kind != volume::BrickKind::Unstructured) continue;
        // One more layer's ray setup, which dispatches nothing unless rays went on: the rays it
        // would start are counted, so that a frame can say what the layer limit cut short.
        const volume::UnstructuredVolume& volume = bricks_.unstructured();
        const volume::RaySetupImages beyond = volume::addRaySetup(graph, setupPipelines_, volume.raySetupBrick(b), view,
                                                                  previousExit, previousTiles, previousRays);
        traversal.raysPastLastLayer = volume::addDepthLayerProbe(
            graph, checkPipeline_, beyond.entryFace, beyond.entryDepth, interval, traversal.raysPastLastLayer, b,
            volume::walkToBox(volume.params(b)), frame_.camera, rect);
    }
    return accumulation;
}

graph::ResourceHandle UnstructuredRenderer::addVolume(graph::FrameGraph& graph, graph::ResourceHandle accumulation,
                                                      TraversalBuffers& traversal, size_t first, size_t last) {
    const uint32_t surfaceLayers = surfaceLayerCount();
    if (surfaceLayers == 0)
        return addBricks(graph, accumulation, volume::addClearRayInterval(graph, width_, height_), traversal, first, last);
    std::vector<volume::SurfaceLayerImages> layers;
    for (uint32_t k = 0; k < surfaceLayers; ++k)
        layers.push_back(volume::addSurfaceLayer(graph, surfacePipelines_, frameResources_, deviceSurfaces_, frame_.camera,
                                                 width_, height_, k == 0 ? graph::ResourceHandle{} : layers[k - 1].depth));
    // The volume before each layer, then the layer; behind the last layer only where the
    // surfaces let light through (rays past an opaque one have terminated).
    const uint32_t segments = surfaces_.opaque() ? surfaceLayers : surfaceLayers + 1;
    for (uint32_t k = 0; k < segments; ++k) {
        const graph::ResourceHandle interval =
            volume::addRayInterval(graph, surfacePipelines_, k == 0 ? graph::ResourceHandle{} : layers[k - 1].depth,
                                   k < surfaceLayers ? layers[k].depth : graph::ResourceHandle{}, width_, height_);
        accumulation = addBricks(graph, accumulation, interval, traversal, first, last);
        if (k < surfaceLayers)
            accumulation =
                volume::addSurfaceComposite(graph, surfacePipelines_, accumulation, layers[k].color, width_, height_);
    }
    return accumulation;
}

FrameReport UnstructuredRenderer::renderAttempt(io::RgbaImage& image, bool dumpImages, size_t bricksPerBatch,
                                                const ProgressCallback* show) {
    FrameReport total;
    const size_t n = order_.size();
    if (!surfaces_.empty()) bricksPerBatch = n;  // surfaces lie between bricks: one batch
    size_t done = 0;
    do {
        const size_t last = std::min(n, done + std::max<size_t>(bricksPerBatch, 1));
        graph::FrameGraph graph;
        graph::ResourceHandle accumulation = graph.importImage("accumulation", accumulation_);
        TraversalBuffers traversal = importTraversalBuffers(graph, done == 0);
        if (done == 0) accumulation = volume::addClearAccumulation(graph, accumulation);
        accumulation = addVolume(graph, accumulation, traversal, done, last);
        volume::addFinishComposite(graph, volumePipelines_, frameResources_, accumulation,
                                   graph.importImage("color", color_), width_, height_);
        io::RgbaImage rendered;
        FrameReport report = runFrameGraph(graph, context_, pool_, color_, dumpImages, rendered);
        addTimings(total, report);
        for (auto& dump : report.dumps) total.dumps.push_back(std::move(dump));
        enlarge(rendered, image);
        done = last;
        if (show) (*show)(image, uint32_t(done), uint32_t(n));
    } while (done < n);
    return total;
}

FrameReport UnstructuredRenderer::renderBatches(io::RgbaImage& image, bool dumpImages, size_t bricksPerBatch,
                                                const ProgressCallback* show) {
    FrameReport total;
    do {
        FrameReport attempt = renderAttempt(image, dumpImages, bricksPerBatch, show);
        addTimings(total, attempt);
        total.dumps = std::move(attempt.dumps);  // those of the frame that counts
    } while (growTraversalDispatches());
    volume::reportTraversalFailures(traversalFailures_.download<uint32_t>(), maxLayers_);
    total.raysPastLastLayer = raysPastLastLayer();
    return total;
}

uint32_t UnstructuredRenderer::raysPastLastLayer() const {
    uint32_t rays = 0;
    for (uint32_t brickRays : raysPastLastLayer_.download<uint32_t>()) rays += brickRays;
    return rays;
}

bool UnstructuredRenderer::growTraversalDispatches() {
    return traversalResume_.loopRunsPerRay() != 0 &&
           dispatches_.growWhereRaysWaited(traversalResume_.records(), traversalResume_.layout(), maxLayers_);
}

FrameReport UnstructuredRenderer::renderFrame(io::RgbaImage& image, bool dumpImages) {
    return renderBatches(image, dumpImages, order_.size(), nullptr);
}

FrameReport UnstructuredRenderer::renderProgressive(io::RgbaImage& image, uint32_t bricksPerUpdate,
                                                    const ProgressCallback& show) {
    return renderBatches(image, false, bricksPerUpdate, &show);
}

FrameReport UnstructuredRenderer::renderAccumulation(io::RgbaImage& accumulation) {
    FrameReport report;
    do {
        graph::FrameGraph graph;
        graph::ResourceHandle image =
            volume::addClearAccumulation(graph, graph.importImage("accumulation", accumulation_));
        TraversalBuffers traversal = importTraversalBuffers(graph, true);
        addVolume(graph, image, traversal, 0, order_.size());
        addTimings(report, runFrameGraph(graph, context_, pool_, accumulation_, false, accumulation));
    } while (growTraversalDispatches());
    volume::reportTraversalFailures(traversalFailures_.download<uint32_t>(), maxLayers_);
    report.raysPastLastLayer = raysPastLastLayer();
    return report;
}

void UnstructuredRenderer::finishOnHost(io::RgbaImage& accumulation) const {
    auto* pixels = reinterpret_cast<glm::vec4*>(accumulation.pixels.data());
    for (size_t p = 0; p < accumulation.pixels.size() / 4; ++p) pixels[p] = volume::finishPixel(frame_, table_, pixels[p]);
}

void UnstructuredRenderer::enlarge(const io::RgbaImage& rendered, io::RgbaImage& image) const {
    if (rendered.width == outWidth_ && rendered.height == outHeight_) {
        image = rendered;
        return;
    }
    // Low quality: each output pixel takes the rendered pixel its centre falls in.
    image.width = outWidth_;
    image.height = outHeight_;
    image.pixels.resize(size_t(outWidth_) * outHeight_ * 4);
    for (uint32_t y = 0; y < outHeight_; ++y) {
        const uint32_t sy = std::min(rendered.height - 1, uint32_t(uint64_t(y) * rendered.height / outHeight_));
        for (uint32_t x = 0; x < outWidth_; ++x) {
            const uint32_t sx = std::min(rendered.width - 1, uint32_t(uint64_t(x) * rendered.width / outWidth_));
            std::memcpy(&image.pixels[(size_t(y) * outWidth_ + x) * 4],
                        &rendered.pixels[(size_t(sy) * rendered.width + sx) * 4], 4 * sizeof(float));
        }
    }
}

void UnstructuredRenderer::renderReference(io::RgbaImage& image, unsigned threads) const {
    const uint32_t surfaceLayers = surfaceLayerCount();
    const std::vector<volume::SurfaceLayer> layers =
        volume::renderSurfaceLayersReference(surfaces_, frame_, table_, surfaceLayers);
    volume::AccumulationImage accumulation(width_, height_);
    // As addVolume: the bricks before each surface layer, the layer, and the bricks behind the last.
    for (size_t segment = 0; segment <= layers.size(); ++segment) {
        const std::vector<glm::vec2> intervals =
            layers.empty() ? std::vector<glm::vec2>{} : volume::rayIntervals(layers, segment, size_t(width_) * height_);
        for (uint32_t b : order_) {
            const volume::BrickKind kind = bricks_.kind(b);
            if (kind == volume::BrickKind::Unstructured)
                volume::renderUnstructuredBrickReference(bricked_.bricks[b], b, brickValues_[b], sampling_[b], frame_,
                                                         table_, maxLayers_, accumulation, threads, intervals);
            else
                volume::renderResampledBrickReference(bricks_.hostShell(b), bricks_.downloadVoxels(b),
                                                      bricks_.params(b, tint_ && kind == volume::BrickKind::Structured),
                                                      frame_, table_, maxLayers_, accumulation, intervals,
                                                      bricks_.occupancyWords(b));
        }
        if (segment < layers.size()) volume::compositeSurfaceLayer(accumulation, layers[segment]);
    }
    io::RgbaImage rendered;
    copyPixels(volume::finishImage(frame_, table_, accumulation), width_, height_, rendered);
    enlarge(rendered, image);
}

MemoryReport UnstructuredRenderer::memory() const {
    return {bricks_.budgetBytes(),
            bricks_.peakBytes() + deviceSurfaces_.residentBytes() + frameResources_.table().buffer().size(),
            bricks_.counts()};
}

}  // namespace facetray::job
