// A line plot (parallel coordinates, time series, phase space) with coherent noise (thesis
// §3.4) of a table or of a mesh's cell fields over its time steps: the data is binned on the
// host once, every frame runs the GPU passes of engine/lines from the tensor accumulation to
// the modulated picture.
#pragma once

#include <memory>

#include "job/renderer.h"
#include "lines/binned_series_pass.h"
#include "lines/binning.h"
#include "lines/diffusion_pass.h"
#include "lines/line_image_pass.h"
#include "lines/line_plot_reference.h"
#include "lines/noise_compositing_pass.h"
#include "lines/tensor_accumulation_pass.h"
#include "lines/tensor_pyramid_pass.h"

namespace facetray::job {

class LineRenderer : public Renderer {
public:
    LineRenderer(gpu::Context& context, const scene::Scene& scene);
    FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) override;
    void renderReference(io::RgbaImage& image, unsigned threads) const override;
    MemoryReport memory() const override;
    void setCamera(const scene::Camera&) override {}  // a plot has no 3D camera
    // The density colours and background again; the binned data stays.
    void setOptics(const scene::Scene& scene) override;

    const lines::BinningStats& binning() const { return stats_; }
    double binningMs() const { return binningMs_; }

private:
    // Pyramid, diffusion and compositing of one tensor image; `subset` prefixes image names.
    graph::ResourceHandle addCoherentNoise(graph::FrameGraph& graph, graph::ResourceHandle tensor, const std::string& subset) const;

    gpu::Context& context_;
    lines::LinePlotParams params_;
    bool bandwidthProbe_;
    lines::BinningStats stats_;
    double binningMs_ = 0.0;
    std::vector<lines::WeightedSegment> segments_;  // pixel space
    lines::SegmentBuffer buffer_;
    lines::TensorAccumulationPipelines accumulation_;
    lines::TensorPyramidPipelines pyramid_;
    lines::DiffusionPipelines diffusion_;
    lines::NoiseCompositingPipeline compositing_;
    lines::LineImagePipeline image_;
    lines::BinnedSeriesPipeline binnedSeries_;
    gpu::Image color_;
    graph::ResourcePool pool_;
};

// The plot's parameters from the scene's "lines" section and render settings.
lines::LinePlotParams linePlotParams(const scene::Scene& scene);
// What of them the scene's optics set (copyOptics): the density colours and background.
void setDensityOptics(lines::DensityParams& density, const scene::Scene& scene);

}  // namespace facetray::job
