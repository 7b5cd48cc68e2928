// Every GPU pass of the line pipeline against its C++ reference on small inputs.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "lines/binned_series_pass.h"
#include "lines/diffusion.h"
#include "lines/diffusion_pass.h"
#include "lines/tensor_accumulation.h"
#include "lines/tensor_accumulation_pass.h"
#include "lines/tensor_pyramid.h"
#include "lines/tensor_pyramid_pass.h"
#include "support/gpu_test.h"

namespace facetray::lines {
namespace {

using graph::ExecuteOptions;
using graph::ExecuteResult;
using graph::FrameGraph;
using graph::ResourcePool;

class LinePassTest : public testing::GpuTest {
protected:
    ExecuteResult run(FrameGraph& graph) {
        ResourcePool pool(context());
        ExecuteOptions options;
        options.dumpImages = true;
        return graph.execute(context(), pool, options);
    }

    static FloatImage dumped(const ExecuteResult& result, const std::string& pass, const std::string& resource) {
        for (const graph::DumpedImage& d : result.dumps)
            if (d.pass == pass && d.resource == resource) {
                FloatImage image(d.width, d.height, d.format == VK_FORMAT_R32_SFLOAT ? 1 : 4);
                EXPECT_EQ(d.texels.size(), image.values.size() * sizeof(float));
                std::memcpy(image.values.data(), d.texels.data(), d.texels.size());
                return image;
            }
        ADD_FAILURE() << "no dump of " << pass << "." << resource;
        return {};
    }

    gpu::Image upload(const FloatImage& image) {
        gpu::Image gpuImage(context(), image.width, image.height,
                            image.channels == 1 ? VK_FORMAT_R32_SFLOAT : VK_FORMAT_R32G32B32A32_SFLOAT);
        gpuImage.upload(std::as_bytes(std::span(image.values)));
        return gpuImage;
    }
};

// Largest absolute difference, and how many values differ by more than `tolerance`.
std::pair<float, size_t> difference(const FloatImage& a, const FloatImage& b, float tolerance) {
    EXPECT_EQ(a.values.size(), b.values.size());
    float worst = 0.0f;
    size_t over = 0;
    for (size_t i = 0; i < std::min(a.values.size(), b.values.size()); ++i) {
        const float e = std::abs(a.values[i] - b.values[i]);
        worst = std::max(worst, e);
        over += e > tolerance;
    }
    return {worst, over};
}

std::vector<WeightedSegment> randomSegments(uint32_t width, uint32_t height, size_t count, uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> x(-5.0f, float(width) + 5.0f), y(-5.0f, float(height) + 5.0f), unit(0.0f, 1.0f);
    std::vector<WeightedSegment> segments;
    for (size_t i = 0; i < count; ++i)
        // Every other segment is a bin's parallelogram.
        segments.push_back({x(random), y(random), x(random), y(random), float(1 + random() % 5),
                            DoiTriple(unit(random), unit(random), unit(random)), DoiTriple(unit(random), unit(random), unit(random)),
                            i % 2 ? 3.0f * unit(random) : 0.0f});
    return segments;
}

TEST_F(LinePassTest, AccumulationMatchesTheReference) {
    const uint32_t width = 48, height = 40;
    const auto segments = randomSegments(width, height, 400, 3);
    const TensorImages expected = accumulateTensors(segments, width, height);
    TensorAccumulationPipelines pipelines(context());
    SegmentBuffer buffer(context(), segments);
    FrameGraph graph;
    const TensorHandles handles = addTensorAccumulation(graph, pipelines, buffer, width, height);
    graph.markOutput(handles.context);
    graph.markOutput(handles.focus);
    graph.markOutput(handles.doi);
    const ExecuteResult result = run(graph);
    // Integer sums: equal up to a rounding of one contribution where the shader's float
    // direction differs from the host's in the last bit.
    const float unit = 1.0f / kTensorFixedPointScale;
    auto [worstContext, overContext] = difference(dumped(result, "resolve_tensor", "tensor"), expected.context, 5.0f * unit);
    auto [worstFocus, overFocus] = difference(dumped(result, "resolve_tensor", "focus_tensor"), expected.focus, 5.0f * unit);
    auto [worstDoi, overDoi] = difference(dumped(result, "resolve_tensor", "doi_sums"), expected.doi, 5.0f * unit);
    EXPECT_LE(worstContext, 5.0f * unit);
    EXPECT_LE(worstFocus, 5.0f * unit);
    EXPECT_LE(worstDoi, 5.0f * unit);
    EXPECT_EQ(overContext + overFocus + overDoi, 0u);
    float covered = 0.0f;
    for (size_t p = 0; p < expected.context.pixelCount(); ++p) covered += expected.context.values[4 * p + 3] > 0.0f;
    EXPECT_GT(covered, 0.5f * width * height);  // the test draws over most of the image
}

// The accumulation with direction fields, then the binned time series' post-processing.
TEST_F(LinePassTest, BinnedSeriesMatchesTheReference) {
    const uint32_t width = 56, height = 40;
    std::vector<WeightedSegment> segments = randomSegments(width, height, 300, 11);
    for (WeightedSegment& s : segments)  // time series: every line runs to the right
        if (s.x1 < s.x0) std::swap(s.x0, s.x1), std::swap(s.y0, s.y1), std::swap(s.doi0, s.doi1);
    const TensorImages expected = accumulateTensors(segments, width, height, true);
    BinnedSeriesParams params;
    params.relief = 2.0f;
    const FloatImage expectedImage = binnedSeriesImage(expected.doi, expected.directions, DensityParams{}, params);

    TensorAccumulationPipelines accumulation(context());
    BinnedSeriesPipeline series(context());
    SegmentBuffer buffer(context(), segments);
    FrameGraph graph;
    const TensorHandles handles = addTensorAccumulation(graph, accumulation, buffer, width, height, true);
    const graph::ResourceHandle colour = graph.createImage("series", {width, height, VK_FORMAT_R32G32B32A32_SFLOAT});
    graph.markOutput(addBinnedSeries(graph, series, handles, colour, width, height, DensityParams{}, params));
    const ExecuteResult result = run(graph);
    const float unit = 1.0f / kTensorFixedPointScale;
    EXPECT_LE(difference(dumped(result, "resolve_tensor", "doi_sums"), expected.doi, 5.0f * unit).first, 5.0f * unit);
    // A streamlet that crosses a pixel border where the host's rounding differs takes another
    // noise sample: a few values may differ by one sample's share, the rest agree closely.
    const auto [worst, over] = difference(dumped(result, "binned_series", "series"), expectedImage, 2e-3f);
    EXPECT_LE(over, expectedImage.values.size() / 50) << "worst " << worst;
    size_t lit = 0;
    for (size_t p = 0; p < expectedImage.pixelCount(); ++p) lit += expected.doi.values[4 * p + 3] > 0.0f;
    EXPECT_GT(lit, expectedImage.pixelCount() / 2);
}

TEST_F(LinePassTest, PyramidLevelsMatchTheReference) {
    const uint32_t width = 37, height = 22;  // odd sizes on the way down
    const FloatImage tensor = accumulateTensors(randomSegments(width, height, 200, 5), width, height).context;
    const auto expected = tensorPyramid(tensor);
    TensorPyramidPipelines pipelines(context());
    const gpu::Image input = upload(tensor);
    FrameGraph graph;
    const auto levels = addTensorPyramid(graph, pipelines, graph.importImage("tensor", input), width, height, 99);
    ASSERT_EQ(levels.size(), expected.size());
    for (const PyramidLevel& level : levels) graph.markOutput(level.anisotropy), graph.markOutput(level.diffusion);
    const ExecuteResult result = run(graph);
    for (size_t i = 0; i < levels.size(); ++i) {
        const uint32_t level = uint32_t(i + 1);
        ASSERT_EQ(levels[i].width, expected[i].width);
        ASSERT_EQ(levels[i].height, expected[i].height);
        if (i > 0) {
            EXPECT_LE(difference(dumped(result, "downsample_tensor", levelName("tensor", level)), expected[i], 1e-4f).first, 1e-4f)
                << level;
        }
        EXPECT_LE(difference(dumped(result, "tensor_level", levelName("diffusion_tensor", level)), diffusionTensor(expected[i]), 1e-5f).first, 1e-5f) << level;
        EXPECT_LE(difference(dumped(result, "tensor_level", levelName("anisotropy", level)), fractionalAnisotropy(expected[i]), 1e-5f).first, 1e-5f) << level;
    }
}

TEST_F(LinePassTest, DiffusionMatchesTheReference) {
    const uint32_t width = 43, height = 31;  // not a whole number of 4-pixel runs
    const FloatImage D = diffusionTensor(accumulateTensors(randomSegments(width, height, 150, 8), width, height).context);
    const DiffusionParams params{21, 0.45f, 0.05f, 4};  // odd: the noise starts in the scratch image
    const FloatImage expected = diffuse(D, whiteNoise(width, height, 2, params.seed), params);
    DiffusionPipelines pipelines(context());
    const gpu::Image input = upload(D);
    FrameGraph graph;
    graph.markOutput(addDiffusion(graph, pipelines, graph.importImage("diffusion_tensor_2", input), width, height, 2, params));
    const ExecuteResult result = run(graph);
    const FloatImage actual = dumped(result, "diffuse_noise", "noise_2");
    EXPECT_LE(difference(actual, expected, 1e-4f).first, 1e-4f);
    EXPECT_NE(actual.values, whiteNoise(width, height, 2, params.seed).values);
}

}  // namespace
}  // namespace facetray::lines
