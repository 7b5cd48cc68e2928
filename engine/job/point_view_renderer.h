// A scatterplot or histogram (lines/point_views.h) of a table or of a mesh's cell fields: the
// view's image of counts and DOI sums is made on the host once; every frame colours it on the
// GPU by the pass the line plots end with ("finish_lines": density through its transfer
// function, four-level focus+context colouring), without coherent noise.
#pragma once

#include "job/renderer.h"
#include "lines/float_image.h"
#include "lines/line_image_pass.h"
#include "lines/line_plot_reference.h"

namespace facetray::job {

class PointViewRenderer : public Renderer {
public:
    PointViewRenderer(gpu::Context& context, const scene::Scene& scene);
    FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) override;
    void renderReference(io::RgbaImage& image, unsigned threads) const override;
    MemoryReport memory() const override;
    void setCamera(const scene::Camera&) override {}  // a plot has no 3D camera
    // The density colours and background again; the binned data stays.
    void setOptics(const scene::Scene& scene) override;

    // (Σ count·doi_c, Σ count·doi_d, Σ count·doi_s, L) per pixel.
    const lines::FloatImage& sums() const { return sums_; }

private:
    gpu::Context& context_;
    lines::LinePlotParams params_;
    lines::FloatImage sums_;
    lines::LineImagePipeline image_;
    gpu::Image sumsImage_, noNoise_;
    gpu::Buffer maxCount_;
    gpu::Image color_;
    graph::ResourcePool pool_;
};

}  // namespace facetray::job
