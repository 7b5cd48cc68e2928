#include "job/line_renderer.h"

#include <chrono>
#include <cstring>
#include <stdexcept>

#include "job/frame_runner.h"
#include "job/plot_data.h"
#include "job/progress.h"
#include "lines/line_sources.h"

namespace facetray::job {

namespace {

// The table binned (or kept exact) into pixel-space segments.
std::vector<lines::WeightedSegment> plotSegments(gpu::Context& context, const scene::Scene& scene, lines::BinningStats& stats,
                                                 double& binningMs) {
    const scene::LinePlotSpec& spec = *scene.lines;
    const PlotData data = loadPlotData(context, scene);
    const lines::LineView view = lineView(spec);
    const auto groups = lines::segmentGroups(data.table, view, data.doi);
    ProgressStep step(spec.exact ? "collecting segments" : "binning segments");
    const auto start = std::chrono::steady_clock::now();
    std::vector<lines::WeightedSegment> segments;
    if (spec.exact) {
        segments = lines::exactSegments(groups);
        stats = {segments.size(), segments.size()};
    } else {
        segments = lines::binSegments(groups, spec.bins, &stats);
    }
    binningMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return lines::toPixels(std::move(segments), {scene.render.width, scene.render.height, spec.margin});
}

}  // namespace

void setDensityOptics(lines::DensityParams& density, const scene::Scene& scene) {
    density.colours = scene.transfer;
    density.background = scene.render.background;
}

lines::LinePlotParams linePlotParams(const scene::Scene& scene) {
    const scene::LinePlotSpec& spec = *scene.lines;
    lines::LinePlotParams params;
    params.width = scene.render.width;
    params.height = scene.render.height;
    params.density.transfer = spec.density == "linear"   ? lines::DensityTransfer::Linear
                              : spec.density == "colour" ? lines::DensityTransfer::Colour
                                                         : lines::DensityTransfer::Log;
    setDensityOptics(params.density, scene);
    params.diffusion = {spec.iterations, spec.dt, spec.contrast, spec.seed};
    params.compositing = {spec.levels, spec.d};
    params.gamma = spec.gamma;
    params.hasFocus = !spec.focusColumn.empty() || !scene.doi.empty();
    params.focusContext = !params.hasFocus || spec.focusNoise == "context" ? lines::FocusContext::ContextOnly
                          : spec.focusNoise == "blend"                      ? lines::FocusContext::Blend
                                                                            : lines::FocusContext::Separate;
    params.focusWeight = spec.focusWeight;
    if (spec.binnedSeries) {
        const scene::BinnedSeriesSpec& b = *spec.binnedSeries;
        lines::BinnedSeriesParams series;
        series.scale = b.scale, series.offset = b.offset, series.gamma = b.gamma;
        series.ws = b.ws, series.wc = b.wc, series.wl = b.wl;
        series.licSteps = b.licSteps;
        series.seed = spec.seed;
        params.binnedSeries = series;
    }
    return params;
}

LineRenderer::LineRenderer(gpu::Context& context, const scene::Scene& scene)
    : context_(context),
      params_(linePlotParams(scene)),
      bandwidthProbe_(scene.lines->bandwidthProbe),
      segments_(plotSegments(context, scene, stats_, binningMs_)),
      buffer_(context, segments_),
      accumulation_(context),
      pyramid_(context),
      diffusion_(context),
      compositing_(context),
      image_(context, params_.density),
      binnedSeries_(context),
      color_(context, params_.width, params_.height, VK_FORMAT_R32G32B32A32_SFLOAT),
      pool_(context) {
    lines::checkDiffusionParams(params_.diffusion);
}

graph::ResourceHandle LineRenderer::addCoherentNoise(graph::FrameGraph& graph, graph::ResourceHandle tensor,
                                                   const std::string& subset) const {
    const uint32_t width = params_.width, height = params_.height;
    const auto levels = lines::addTensorPyramid(graph, pyramid_, tensor, width, height, lines::compositeLevels(width, height), subset);
    std::vector<graph::ResourceHandle> anisotropy, noise;
    for (const lines::PyramidLevel& level : levels) anisotropy.push_back(level.anisotropy);
    for (uint32_t i = 0; i < std::min<uint32_t>(params_.compositing.n, uint32_t(levels.size())); ++i)
        noise.push_back(lines::addDiffusion(graph, diffusion_, levels[i].diffusion, levels[i].width, levels[i].height, i + 1,
                                            params_.diffusion, subset));
    if (bandwidthProbe_ && subset.empty())
        lines::addDiffusionBandwidthProbe(graph, diffusion_, levels[0].diffusion, width, height, params_.diffusion.iterations);
    lines::CompositingParams compositing = params_.compositing;
    compositing.n = uint32_t(noise.size());
    return lines::addNoiseCompositing(graph, compositing_, anisotropy, noise, width, height, compositing, subset);
}

void LineRenderer::setOptics(const scene::Scene& scene) {
    setDensityOptics(params_.density, scene);
    image_.setColours(params_.density);
}

FrameReport LineRenderer::renderFrame(io::RgbaImage& image, bool dumpImages) {
    const uint32_t width = params_.width, height = params_.height;
    graph::FrameGraph graph;
    if (params_.binnedSeries) {
        const lines::TensorHandles tensors = lines::addTensorAccumulation(graph, accumulation_, buffer_, width, height, true);
        lines::addBinnedSeries(graph, binnedSeries_, tensors, graph.importImage("color", color_), width, height, params_.density,
                               *params_.binnedSeries);
        return runFrameGraph(graph, context_, pool_, color_, dumpImages, image);
    }
    const lines::TensorHandles tensors = lines::addTensorAccumulation(graph, accumulation_, buffer_, width, height);
    lines::LineImageInputs inputs{tensors.context, tensors.doi, tensors.maxCount, {}, {}, 0.0f, params_.hasFocus};
    switch (params_.focusContext) {
        case lines::FocusContext::ContextOnly: inputs.coherentNoise = addCoherentNoise(graph, tensors.context, ""); break;
        case lines::FocusContext::Blend:
            inputs.coherentNoise = addCoherentNoise(
                graph, lines::addTensorBlend(graph, accumulation_, tensors, width, height, 1.0f, params_.focusWeight), "");
            break;
        case lines::FocusContext::Separate:
            inputs.coherentNoise = addCoherentNoise(graph, tensors.context, "");
            inputs.focusNoise = addCoherentNoise(graph, tensors.focus, "focus_");
            inputs.focusNoiseWeight = lines::focusNoiseWeight(params_);
            break;
    }
    lines::addLineImage(graph, image_, inputs, graph.importImage("color", color_), width, height, params_.density, params_.gamma);
    return runFrameGraph(graph, context_, pool_, color_, dumpImages, image);
}

void LineRenderer::renderReference(io::RgbaImage& image, unsigned) const {
    const lines::FloatImage plot = lines::renderLinePlotReference(segments_, params_);
    image.width = plot.width;
    image.height = plot.height;
    image.pixels = plot.values;
}

MemoryReport LineRenderer::memory() const { return {0, buffer_.buffer().size()}; }

}  // namespace facetray::job
