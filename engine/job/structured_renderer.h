// A regular volume rendered by the structured-brick marcher (thesis §2.3.1.5).
#pragma once

#include <memory>

#include "job/renderer.h"
#include "volume/reference_marcher.h"
#include "volume/structured_march_pass.h"

namespace facetray::job {

class StructuredRenderer : public Renderer {
public:
    StructuredRenderer(gpu::Context& context, const scene::Scene& scene, volume::ScalarGrid grid,
                       size_t maxBrickVoxels = size_t(1) << 24);
    FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) override;
    void renderReference(io::RgbaImage& image, unsigned threads) const override;
    MemoryReport memory() const override;
    void setCamera(const scene::Camera& camera) override;
    // The table, frame and macro-cell occupancy again; the bricks' voxels stay.
    void setOptics(const scene::Scene& scene) override;

    const volume::MarchFrame& frame() const { return frame_; }

private:
    gpu::Context& context_;
    uint32_t width_, height_;
    volume::ScalarGrid grid_;  // kept for the reference render
    volume::VolumePipelines pipelines_;
    volume::VolumeFrameResources frameResources_;
    volume::StructuredVolume volume_;
    std::vector<glm::vec4> table_;
    volume::MarchFrame frame_;
    std::vector<uint32_t> order_;
    gpu::Image color_;
    graph::ResourcePool pool_;
};

// Throws what a regular volume cannot draw: a mesh boundary (it has none).
void checkGridOptics(const scene::Scene& scene);

// The sample step a scene without one gets: half the smallest voxel spacing.
float defaultGridStep(const volume::ScalarGrid& grid);

}  // namespace facetray::job
