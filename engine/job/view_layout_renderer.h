// Several views of one scene side by side (its `views` section): the volume view and
// attribute views (line plots, scatterplots, histograms), each rendered by its own renderer at
// render.size into one image, left to right. Every view reads the scene's one feature tree,
// so a selection shows in all of them (thesis §3.2, linked views).
#pragma once

#include <memory>
#include <vector>

#include "job/renderer.h"

namespace facetray::job {

class ViewLayoutRenderer : public Renderer {
public:
    // Each view's renderer comes from makeRenderer on its single-view scene; what the volume
    // view fills in (camera framing, transfer range) is filled into `scene`.
    ViewLayoutRenderer(gpu::Context& context, scene::Scene& scene);
    FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) override;
    void renderReference(io::RgbaImage& image, unsigned threads) const override;
    MemoryReport memory() const override;
    // The volume view takes it; the attribute views ignore it.
    void setCamera(const scene::Camera& camera) override;
    // Every view takes it.
    void setOptics(const scene::Scene& scene) override;
    // The volume view's.
    const mesh::FieldCatalog* meshFields() const override;

private:
    std::vector<std::unique_ptr<scene::Scene>> scenes_;  // one per view; the renderers may keep references
    std::vector<std::unique_ptr<Renderer>> views_;
};

// The single-view scene of view `index`: the scene without its `views`, with that view's
// `lines` section (none for the volume view).
scene::Scene viewScene(const scene::Scene& scene, size_t index);

// Copies `view` into `image` with its left edge at column `x` (same height).
void placeView(io::RgbaImage& image, const io::RgbaImage& view, uint32_t x);

}  // namespace facetray::job
