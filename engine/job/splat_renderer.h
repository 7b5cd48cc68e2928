// A mesh drawn as the splat overview (thesis §4.2.2.2, volume/splat_overview.h): every cell a
// Gaussian splat, for browsing time steps quickly while the ray caster would refine.
#pragma once

#include "job/renderer.h"
#include "job/unstructured_renderer.h"
#include "mesh/mesh.h"
#include "volume/splat_overview_pass.h"

namespace facetray::job {

class SplatRenderer : public Renderer {
public:
    // The scalar and DOI per cell: the field's cell values, or the mean of a cell's points.
    SplatRenderer(gpu::Context& context, const scene::Scene& scene, const mesh::Mesh& mesh, const SceneField& field);
    FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) override;
    void renderReference(io::RgbaImage& image, unsigned threads) const override;
    MemoryReport memory() const override;
    // Re-bins the splats for the camera and uploads the bins; the cells' values stay.
    void setCamera(const scene::Camera& camera) override;
    // The table and frame again; bins and cell values stay.
    void setOptics(const scene::Scene& scene) override;
    // The mesh's catalog, kept without the mesh (names, time steps, the loader).
    const mesh::FieldCatalog* meshFields() const override { return &fields_; }

private:
    gpu::Context& context_;
    mesh::FieldCatalog fields_;
    uint32_t width_, height_;
    std::vector<glm::vec4> table_;
    volume::MarchFrame frame_;
    volume::SplatStyle style_;
    volume::SplatCells cells_;
    float radiusScale_;
    volume::SplatBins bins_;
    std::vector<glm::vec2> values_;
    volume::VolumePipelines volumePipelines_;
    volume::SplatPipelines splatPipelines_;
    volume::VolumeFrameResources frameResources_;
    volume::DeviceSplats splats_;
    gpu::Image color_;
    graph::ResourcePool pool_;
};

}  // namespace facetray::job
