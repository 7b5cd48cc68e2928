#include "job/point_view_renderer.h"

#include <cstring>

#include "job/frame_runner.h"
#include "job/line_renderer.h"
#include "job/plot_data.h"
#include "job/progress.h"
#include "lines/density.h"
#include "lines/point_views.h"
#include "lines/tensor_accumulation.h"

namespace facetray::job {

namespace {

lines::FloatImage viewSums(gpu::Context& context, const scene::Scene& scene) {
    const PlotData data = loadPlotData(context, scene);
    const scene::LinePlotSpec& spec = *scene.lines;
    const lines::LineView view = lineView(spec);
    const lines::PlotFrame frame{scene.render.width, scene.render.height, spec.margin};
    ProgressStep step(std::string("binning the ") + spec.view);
    return view.kind == lines::ViewKind::Histogram ? lines::histogramImage(data.table, view, data.doi, spec.bins, frame)
                                                   : lines::scatterplotImage(data.table, view, data.doi, frame);
}

std::vector<std::byte> texels(const lines::FloatImage& image) {
    std::vector<std::byte> bytes(image.values.size() * sizeof(float));
    std::memcpy(bytes.data(), image.values.data(), bytes.size());
    return bytes;
}

}  // namespace

PointViewRenderer::PointViewRenderer(gpu::Context& context, const scene::Scene& scene)
    : context_(context),
      params_(linePlotParams(scene)),
      sums_(viewSums(context, scene)),
      image_(context, params_.density),
      sumsImage_(context, params_.width, params_.height, VK_FORMAT_R32G32B32A32_SFLOAT),
      noNoise_(context, params_.width, params_.height, VK_FORMAT_R32_SFLOAT),
      maxCount_(context, sizeof(uint32_t)),
      color_(context, params_.width, params_.height, VK_FORMAT_R32G32B32A32_SFLOAT),
      pool_(context) {
    sumsImage_.upload(texels(sums_));
    noNoise_.upload(texels(lines::FloatImage(params_.width, params_.height, 1)));
    const uint32_t maxL = uint32_t(lines::toFixedPoint(lines::maxLineCount(sums_)));
    maxCount_.upload(&maxL, sizeof(maxL));
}

void PointViewRenderer::setOptics(const scene::Scene& scene) {
    setDensityOptics(params_.density, scene);
    image_.setColours(params_.density);
}

FrameReport PointViewRenderer::renderFrame(io::RgbaImage& image, bool dumpImages) {
    graph::FrameGraph graph;
    const graph::ResourceHandle sums = graph.importImage("view_sums", sumsImage_);
    // The counts are L of the sums image, which stands for the context tensor; gamma 0: no noise.
    const lines::LineImageInputs inputs{sums, sums, graph.importBuffer("max_count", maxCount_), graph.importImage("no_noise", noNoise_),
                                        {}, 0.0f, params_.hasFocus};
    lines::addLineImage(graph, image_, inputs, graph.importImage("color", color_), params_.width, params_.height, params_.density,
                        0.0f);
    return runFrameGraph(graph, context_, pool_, color_, dumpImages, image);
}

void PointViewRenderer::renderReference(io::RgbaImage& image, unsigned) const {
    const lines::FloatImage plot = lines::densityImage(sums_, params_.hasFocus ? sums_ : lines::FloatImage(), params_.density);
    image.width = plot.width;
    image.height = plot.height;
    image.pixels = plot.values;
}

MemoryReport PointViewRenderer::memory() const { return {0, sumsImage_.bytes()}; }

}  // namespace facetray::job
