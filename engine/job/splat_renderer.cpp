#include "job/splat_renderer.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "job/frame_runner.h"
#include "mesh/geometry.h"
#include "mesh/point_interpolation.h"

namespace facetray::job {

namespace {

volume::SplatCells splatCells(const mesh::Mesh& mesh) {
    const mesh::CellGeometry geometry = mesh::computeCellGeometry(mesh);
    volume::SplatCells cells;
    cells.centres.reserve(mesh.cellCount);
    cells.radii.reserve(mesh.cellCount);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        cells.centres.emplace_back(geometry.centroids[c]);
        // The radius of the ball of the cell's volume.
        cells.radii.push_back(float(std::cbrt(3.0 * std::abs(geometry.volumes[c]) / (4.0 * std::numbers::pi))));
    }
    return cells;
}

// (scalar, DOI) per cell: cell values as they are, point values averaged over the cell's
// vertices (each vertex once).
std::vector<glm::vec2> cellValues(const mesh::Mesh& mesh, const SceneField& field) {
    std::vector<glm::vec2> values(mesh.cellCount, glm::vec2(0.0f, 1.0f));
    if (field.cell) {
        for (uint32_t c = 0; c < mesh.cellCount; ++c) values[c].x = field.cell->values[c];
        if (!field.cellDoi.empty())
            for (uint32_t c = 0; c < mesh.cellCount; ++c) values[c].y = field.cellDoi[c];
        return values;
    }
    const std::vector<float> scalar = mesh::pointToCellMean(mesh, field.point->values);
    const std::vector<float> doi =
        field.pointDoi.empty() ? std::vector<float>() : mesh::pointToCellMean(mesh, field.pointDoi);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) values[c] = glm::vec2(scalar[c], doi.empty() ? 1.0f : doi[c]);
    return values;
}

// The overview blends emission and absorption and draws nothing but cells.
void checkSplatScene(const scene::Scene& scene) {
    if (scene.render.mode != scene::CompositeMode::EmissionAbsorption)
        throw std::runtime_error(scene.data.path + ": the splat overview blends emission and absorption; "
                                 "render.mode must be emission_absorption");
    if (scene.render.boundary.style != scene::BoundaryStyle::None || !scene.slices.empty() || !scene.context.empty())
        throw std::runtime_error(scene.data.path + ": the splat overview draws cells only (no boundary, slices or context geometry)");
}

}  // namespace

SplatRenderer::SplatRenderer(gpu::Context& context, const scene::Scene& scene, const mesh::Mesh& mesh,
                             const SceneField& field)
    : context_(context),
      fields_(mesh.fields),
      width_(scene.render.width),
      height_(scene.render.height),
      table_(scene.transfer.sampleTable()),
      frame_(volume::makeMarchFrame(scene.camera, scene.transfer, marchSettings(scene, defaultUnstructuredStep(mesh)),
                                    table_.size(), width_, height_)),
      style_{scene.render.splats.context_color, scene.render.splats.context_opacity},
      cells_(splatCells(mesh)),
      radiusScale_(scene.render.splats.radius_scale),
      bins_(volume::binSplats(cells_, frame_.camera, width_, height_, radiusScale_)),
      values_(cellValues(mesh, field)),
      volumePipelines_(context),
      splatPipelines_(context),
      frameResources_(context),
      splats_(context, bins_, values_),
      color_(context, width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT),
      pool_(context) {
    checkSplatScene(scene);
    frameResources_.update(frame_, table_);
}

void SplatRenderer::setOptics(const scene::Scene& scene) {
    checkSplatScene(scene);
    table_ = scene.transfer.sampleTable();
    frame_ = withOptics(frame_, scene, table_.size());
    frameResources_.update(frame_, table_);
}

void SplatRenderer::setCamera(const scene::Camera& camera) {
    camera.validate();
    frame_.camera = camera.packed(width_, height_);
    frameResources_.update(frame_, table_);
    bins_ = volume::binSplats(cells_, frame_.camera, width_, height_, radiusScale_);
    splats_ = volume::DeviceSplats(context_, bins_, values_);
}

FrameReport SplatRenderer::renderFrame(io::RgbaImage& image, bool dumpImages) {
    graph::FrameGraph graph;
    auto accumulation = graph.createImage("accumulation", {width_, height_, VK_FORMAT_R32G32B32A32_SFLOAT});
    auto color = graph.importImage("color", color_);
    accumulation = volume::addSplatOverview(graph, splatPipelines_, frameResources_, splats_, style_, accumulation,
                                            width_, height_);
    volume::addFinishComposite(graph, volumePipelines_, frameResources_, accumulation, color, width_, height_);
    return runFrameGraph(graph, context_, pool_, color_, dumpImages, image);
}

void SplatRenderer::renderReference(io::RgbaImage& image, unsigned) const {
    const volume::AccumulationImage accumulation = volume::renderSplatsReference(bins_, values_, frame_, table_, style_);
    copyPixels(volume::finishImage(frame_, table_, accumulation), width_, height_, image);
}

MemoryReport SplatRenderer::memory() const {
    return {0, splats_.residentBytes() + frameResources_.table().buffer().size(), {}};
}

}  // namespace facetray::job
