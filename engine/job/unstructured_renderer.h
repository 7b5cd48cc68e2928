// A mesh (tetrahedra to general polyhedra) rendered by TSFSL ray casting (thesis §2.4):
// per brick, front to back, per depth layer: ray setup, then traversal with sampling and
// compositing into the shared accumulation image.
#pragma once

#include <optional>

#include "job/renderer.h"
#include "mesh/bricks/bricked_mesh.h"
#include "mesh/fields.h"
#include "volume/ray_setup_pass.h"
#include "volume/structured_march_pass.h"
#include "volume/surface_pass.h"
#include "volume/traversal_check_pass.h"
#include "volume/unstructured_traversal_pass.h"

namespace facetray::job {

// One scalar field of a mesh as the renderer takes it: cell values where the field is cell
// data, point values where a smooth sampling mode needs them; and the scene's DOI at the same
// locations (empty: 1 everywhere; scene_doi.h).
struct SceneField {
    std::optional<mesh::FieldData> cell;
    std::optional<mesh::FieldData> point;
    std::vector<float> cellDoi, pointDoi;
};

class UnstructuredRenderer : public Renderer {
public:
    // Bricks whose cells project to one pixel or less sample constant (thesis §2.4.2.3)
    // where the field has cell values; the others use the scene's sampling mode. Surfaces
    // (scene_surfaces.h) are composited with the volume in visibility order.
    UnstructuredRenderer(gpu::Context& context, const scene::Scene& scene, const mesh::Mesh& mesh,
                         const SceneField& field, volume::SurfaceMesh surfaces = {});
    FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) override;
    void renderReference(io::RgbaImage& image, unsigned threads) const override;
    MemoryReport memory() const override;

private:
    // Every brick's ray setup and traversal, each ray limited to `interval`.
    graph::ResourceHandle addBricks(graph::FrameGraph& graph, graph::ResourceHandle accumulation,
                                    graph::ResourceHandle interval, graph::ResourceHandle& failures) const;
    // How many surface layers a frame peels: one suffices where every surface is opaque.
    uint32_t surfaceLayerCount() const;

    gpu::Context& context_;
    uint32_t width_, height_, maxLayers_, maxSurfaceLayers_;
    mesh::bricks::BrickedMesh bricked_;
    std::vector<glm::vec4> table_;
    volume::MarchFrame frame_;
    std::vector<volume::UnstructuredSampling> sampling_;  // per brick
    std::vector<volume::BrickValues> brickValues_;
    volume::VolumePipelines volumePipelines_;
    volume::RaySetupPipelines setupPipelines_;
    volume::UnstructuredPipelines traversalPipelines_;
    volume::TraversalCheckPipeline checkPipeline_;
    volume::VolumeFrameResources frameResources_;
    volume::UnstructuredVolume volume_;
    std::vector<uint32_t> order_;
    volume::SurfaceMesh surfaces_;
    volume::SurfacePipelines surfacePipelines_;
    volume::DeviceSurfaces deviceSurfaces_;
    gpu::Image color_;
    gpu::Buffer traversalFailures_;  // one counter per brick and depth layer
    graph::ResourcePool pool_;
};

// The sample step a scene without one gets: half the edge of a cube of the mean cell volume.
float defaultUnstructuredStep(const mesh::Mesh& mesh);

}  // namespace facetray::job
