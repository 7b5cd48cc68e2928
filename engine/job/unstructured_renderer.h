// A mesh (tetrahedra to general polyhedra) rendered by hybrid ray casting (thesis §2.3, §2.4):
// per brick, front to back, per depth layer into one shared accumulation image: unstructured
// bricks by ray setup and TSFSL traversal, resampled (structured) bricks by ray setup on their
// boundary shell and a march between its entry and exit, empty bricks as their boundary only.
// Which brick takes which form is the memory manager's choice under render.gpu_budget_mib
// (job/hybrid_bricks.h).
#pragma once

#include <memory>
#include <optional>

#include "job/hybrid_bricks.h"
#include "job/renderer.h"
#include "mesh/bricks/bricked_mesh.h"
#include "mesh/fields.h"
#include "volume/ray_setup_pass.h"
#include "volume/resampled_march_pass.h"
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
    // (scene_surfaces.h) are composited with the volume in visibility order. The renderer
    // keeps the mesh for re-classification (setField), and the field (moved in: one copy on
    // the host) for a camera that changes a brick's sampling.
    UnstructuredRenderer(gpu::Context& context, const scene::Scene& scene, std::shared_ptr<const mesh::Mesh> mesh,
                         SceneField field, volume::SurfaceMesh surfaces = {});
    // Bricks built already (one process's part of a mesh, parallel/), and the sample step of
    // the whole mesh (defaultUnstructuredStep), so that every part samples alike.
    UnstructuredRenderer(gpu::Context& context, const scene::Scene& scene, std::shared_ptr<const mesh::Mesh> mesh,
                         mesh::bricks::BrickedMesh bricked, SceneField field, float defaultStep,
                         volume::SurfaceMesh surfaces = {});
    FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) override;
    // The frame up to the accumulation image (premultiplied colour, a = 1 - T), before the
    // background: what sort-last compositing combines (parallel/over_compositing.h).
    FrameReport renderAccumulation(io::RgbaImage& accumulation);
    // finish_composite on the host (finishPixel): a composited accumulation image over the background.
    void finishOnHost(io::RgbaImage& accumulation) const;
    const scene::PackedCamera& camera() const { return frame_.camera; }
    // What the volume passes read of the frame: its MarchFrame and transfer table.
    const volume::MarchFrame& frame() const { return frame_; }
    std::span<const glm::vec4> transferTable() const { return table_; }
    FrameReport renderProgressive(io::RgbaImage& image, uint32_t bricksPerUpdate, const ProgressCallback& show) override;
    void renderReference(io::RgbaImage& image, unsigned threads) const override;
    MemoryReport memory() const override;
    // Per-brick sampling is re-chosen for the camera (bricks re-classified only where it changes).
    void setCamera(const scene::Camera& camera) override;
    // The table and frame again, and the resampled bricks' empty-space occupancy; a new scalar
    // range (the bricks' importance) or a change of whether the boundary is drawn (empty bricks'
    // shells) re-plans the bricks, keeping what stays resident. Cells, values and sampling stay.
    void setOptics(const scene::Scene& scene) override;
    const mesh::FieldCatalog* meshFields() const override { return &mesh_->fields; }
    // New images at the rendered size and sampling re-chosen for it; bricks and TSFSL stay.
    void setQuality(scene::Quality quality) override;

    // A new field or DOI (the same mesh): re-classifies the bricks, keeping what stays resident.
    void setField(SceneField field);
    const HybridBricks& bricks() const { return bricks_; }

private:
    // The traversal's failure counters and waiting rays as the frame graph versions them.
    struct TraversalBuffers {
        graph::ResourceHandle failures, resume, raysPastLastLayer;
    };
    // All imported into `graph`, cleared when `clear` (a frame's first batch).
    TraversalBuffers importTraversalBuffers(graph::FrameGraph& graph, bool clear) const;
    // Adds the layers of bricks order_[first, last) to the graph, each ray limited to `interval`
    // (building the traversal variants they need).
    graph::ResourceHandle addBricks(graph::FrameGraph& graph, graph::ResourceHandle accumulation,
                                    graph::ResourceHandle interval, TraversalBuffers& traversal, size_t first,
                                    size_t last);
    // Bricks order_[first, last) with the surfaces between them in visibility order (all the
    // bricks in one batch where there are surfaces).
    graph::ResourceHandle addVolume(graph::FrameGraph& graph, graph::ResourceHandle accumulation,
                                    TraversalBuffers& traversal, size_t first, size_t last);
    // How many surface layers a frame peels: one suffices where every surface is opaque.
    uint32_t surfaceLayerCount() const;
    // Renders order_ in batches, `show` (when set) after each; fills image at the output size.
    // Renders again, with more traversal dispatches, while rays were left waiting.
    FrameReport renderBatches(io::RgbaImage& image, bool dumpImages, size_t bricksPerBatch, const ProgressCallback* show);
    // One try of renderBatches.
    FrameReport renderAttempt(io::RgbaImage& image, bool dumpImages, size_t bricksPerBatch, const ProgressCallback* show);
    // After a frame: more dispatches for the bricks and layers whose rays were left waiting
    // after their last (traversal_resume_pass.h); true when the frame must be rendered again.
    bool growTraversalDispatches();
    // After a frame: the rays past the bricks' last depth layers (FrameReport).
    uint32_t raysPastLastLayer() const;
    void enlarge(const io::RgbaImage& rendered, io::RgbaImage& image) const;
    // Per-brick sampling for field_: its brick values, re-classification and brick order (the
    // cell means, which no camera changes, stay).
    void useSampling(std::vector<volume::UnstructuredSampling> sampling);
    // The memory plan for brickValues_, sampling_, cellValues_, scalarRange_ and frame_; then the order.
    void classifyBricks();
    // Per brick, under a memory budget, whether the transfer function hides its cells wholly
    // (cellsMayBeVisible), so that the plan leaves it empty; without a budget none is.
    std::vector<bool> hiddenByTransferFunction() const;
    // Throws for optics the renderer cannot take with its surfaces.
    void checkOptics(const scene::Scene& scene) const;
    // order_: the drawn bricks in visibility order for frame_'s camera, without the bricks
    // whose values the transfer function makes wholly transparent.
    void orderBricks();
    bool mayBeVisible(uint32_t brick) const;
    // volume::unstructuredBrickMayBeVisible for the brick's values in its sampling mode;
    // tetrahedra: its cells are all tetrahedra, where every mode samples within their values.
    bool cellsMayBeVisible(uint32_t brick, bool tetrahedra) const;

    gpu::Context& context_;
    std::shared_ptr<const mesh::Mesh> mesh_;
    uint32_t outWidth_, outHeight_;  // the image asked for
    uint32_t width_, height_, maxLayers_;  // rendered (half of it in low quality)
    scene::Quality quality_;
    scene::Sampling sceneSampling_;  // the high-quality sampling
    uint32_t sceneLayers_;           // the high-quality depth layers
    float defaultStep_;
    scene::Camera camera_;           // packed at the rendered size into frame_
    uint32_t maxSurfaceLayers_;
    bool tint_;
    mesh::bricks::BrickedMesh bricked_;
    std::vector<glm::vec4> table_;
    volume::MarchFrame frame_;
    volume::UnstructuredSampling requested_;
    SceneField field_;  // the last setField's, for a camera or quality that changes the sampling
    std::vector<volume::UnstructuredSampling> sampling_;  // per brick
    std::vector<volume::BrickValues> brickValues_;
    std::vector<glm::vec2> valueRanges_;  // per brick, the scalars of brickValues_
    std::vector<bool> hidden_;  // the last plan's hiddenByTransferFunction()
    std::vector<volume::BrickValues> cellValues_;  // per brick, (scalar, DOI) per local cell
    glm::vec2 scalarRange_;
    volume::VolumePipelines volumePipelines_;
    volume::RaySetupPipelines setupPipelines_;
    volume::UnstructuredPipelines traversalPipelines_;
    volume::ResampledMarchPipeline resampledPipeline_;
    volume::TraversalCheckPipeline checkPipeline_;
    volume::VolumeFrameResources frameResources_;
    HybridBricks bricks_;
    std::vector<uint32_t> order_;
    volume::SurfaceMesh surfaces_;
    volume::SurfacePipelines surfacePipelines_;
    volume::DeviceSurfaces deviceSurfaces_;
    gpu::Image accumulation_;  // kept between the batches of a progressive frame
    gpu::Image color_;
    gpu::Buffer traversalFailures_;  // per brick and depth layer volume::kTraversalCheckWords words
    gpu::Buffer raysPastLastLayer_;  // per brick: rays a layer after its last would have started
    volume::TraversalResumeBuffer traversalResume_;
    volume::TraversalDispatches dispatches_;  // per brick and depth layer, learnt from the frames so far
    graph::ResourcePool pool_;
};

// The sample step a scene without one gets: half the edge of a cube of the mean cell volume.
float defaultUnstructuredStep(const mesh::Mesh& mesh);
// The same from the mesh's bounds and cell count, where the mesh is not held whole.
float defaultUnstructuredStep(const mesh::Bounds& bounds, uint64_t cellCount);

}  // namespace facetray::job
