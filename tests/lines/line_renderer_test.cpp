// The whole line-plot frame through the Renderer interface: the GPU frame against the C++
// reference frame for all three views, the dumped tensor image, and a stored golden image.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "io/image_file.h"
#include "job/line_renderer.h"
#include "job/mesh_source.h"
#include "job/mesh_table.h"
#include "job/plot_data.h"
#include "doi/similarity_brush.h"
#include "lines/synthetic_filter.h"
#include "lines/tensor_accumulation.h"
#include "scene/scene.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"

namespace facetray::job {
namespace {

scene::Scene smallScene(const std::string& lines, const std::string& extra = "") {
    const std::string text = R"({"data": {"path": "gen:filter?cells=4000&steps=6&seed=2"}, "lines": )" + lines +
                             R"(, "render": {"size": [96, 72]})" + extra + "}";
    return scene::parseScene(text, "small.json");
}

const char* kParallel = R"({"view": "parallel_coordinates", "axes": ["z", "soot", "temperature", "oxygen"], "bins": 64,
    "margin": 4, "focus": {"column": "cluster", "range": [1, 1]}, "diffusion": {"iterations": 24, "contrast": 0.05},
    "noise_levels": 2, "d": 2})";
const char* kTimeSeries = R"({"view": "time_series", "axes": ["soot"], "density": "linear", "margin": 4,
    "diffusion": {"iterations": 24}, "noise_levels": 2, "d": 2})";
const char* kPhaseSpace = R"({"view": "phase_space", "axes": ["temperature", "oxygen"], "density": "colour", "bins": 128,
    "margin": 4, "diffusion": {"iterations": 24}, "noise_levels": 3, "d": 1})";

class LineRendererTest : public testing::GpuTest {
protected:
    void expectFrameMatchesReference(const std::string& name, const std::string& lines, const std::string& extra = "") {
        scene::Scene scene = smallScene(lines, extra);
        LineRenderer renderer(context(), scene);
        io::RgbaImage gpu, reference;
        renderer.renderFrame(gpu, false);
        renderer.renderReference(reference, 1);
        testing::expectImagesMatch(name, gpu, reference, 0.02, 0.002);
        double sum = 0.0;
        for (float v : gpu.pixels) sum += v;
        EXPECT_GT(sum, 0.05 * double(gpu.pixels.size()) / 4.0) << name << ": the plot is nearly black";
    }
};

TEST_F(LineRendererTest, ParallelCoordinatesMatchTheReference) { expectFrameMatchesReference("lines_parallel", kParallel); }
TEST_F(LineRendererTest, TimeSeriesMatchTheReference) { expectFrameMatchesReference("lines_time_series", kTimeSeries); }
const char* kPhaseColours = R"(, "transfer_function": {"colors": [[0, 0.2, 0.3, 0.8], [1, 0.8, 0.1, 0.1]], "opacity": [[0, 1], [1, 1]]})";

TEST_F(LineRendererTest, PhaseSpaceMatchesTheReference) { expectFrameMatchesReference("lines_phase_space", kPhaseSpace, kPhaseColours); }

// Renderer::setOptics: new density colours and background on the binned plot equal a plot built
// with them (the colour density reads the transfer function's colours).
TEST_F(LineRendererTest, SetOpticsEqualsANewPlot) {
    scene::Scene original = smallScene(kPhaseSpace, kPhaseColours);
    LineRenderer renderer(context(), original);
    io::RgbaImage before, actual, expected;
    renderer.renderFrame(before, false);
    scene::Scene changed = original;
    changed.transfer.colors = {{0.0f, {0.9f, 0.9f, 0.2f}}, {0.6f, {0.1f, 0.8f, 0.4f}}, {1.0f, {0.3f, 0.1f, 0.9f}}};
    changed.render.background = glm::vec3(0.2f, 0.1f, 0.3f);
    renderer.setOptics(changed);
    renderer.renderFrame(actual, false);
    LineRenderer(context(), changed).renderFrame(expected, false);
    testing::expectImagesMatch("lines_set_optics", actual, expected, 1e-6, 1e-8);
    EXPECT_GT(testing::compareImages(before, actual, 0.02).pixelsOver, size_t(actual.width) * actual.height / 10);
}

// Two features: (z small AND r small) OR the cold-wall cluster; the view owns the z brush.
const char* kTwoFeatures = R"(, "doi": {"features": [
    {"criteria": [{"field": "z", "inner": [0, 0.4], "outer": [0, 0.6]}, {"field": "r", "inner": [0, 0.5], "outer": [0, 0.7]}]},
    {"criteria": [{"field": "cluster", "inner": [2, 2]}]}]})";
const char* kFourLevelParallel = R"({"view": "parallel_coordinates", "axes": ["z", "r", "soot", "temperature"], "bins": 64,
    "margin": 4, "view_criterion": {"feature": 0, "criteria": [0]}, "diffusion": {"iterations": 24, "contrast": 0.05},
    "noise_levels": 2, "d": 2})";
const char* kScatterplot = R"({"view": "scatterplot", "axes": ["z", "soot"], "margin": 4,
    "view_criterion": {"feature": 0, "criteria": [0]}})";
const char* kHistogram = R"({"view": "histogram", "axes": ["r"], "bins": 24, "margin": 4,
    "view_criterion": {"feature": 0, "criteria": [1]}})";

const char* kBinnedSeries = R"({"view": "time_series", "axes": ["soot"], "bins": 64, "margin": 4,
    "view_criterion": {"feature": 0, "criteria": [0]}, "binned_series": {"scale": 1.2, "gamma": 0.7}})";

// Pixels tinted by each colour of Figure 3.3 (blended with the grey of unselected lines):
// yellow (this view's brush only), red (its feature), green (the other feature of the set).
void expectFourLevels(const std::string& name, const io::RgbaImage& image) {
    size_t yellow = 0, red = 0, green = 0;
    for (size_t p = 0; p < image.pixels.size() / 4; ++p) {
        const float r = image.pixels[4 * p], g = image.pixels[4 * p + 1], b = image.pixels[4 * p + 2];
        yellow += r > 1.3f * b && g > 1.3f * b && g > 0.7f * r && r > 0.7f * g && r > 0.1f;
        red += r > 1.5f * g && r > 1.5f * b && r > 0.1f;
        green += g > 1.3f * r && g > 1.3f * b && g > 0.1f;
    }
    EXPECT_GT(yellow, 20u) << name;
    EXPECT_GT(red, 20u) << name;
    EXPECT_GT(green, 20u) << name;
}

TEST_F(LineRendererTest, FourLevelParallelCoordinatesMatchTheReference) {
    expectFrameMatchesReference("lines_four_level", kFourLevelParallel, kTwoFeatures);
    scene::Scene scene = smallScene(kFourLevelParallel, kTwoFeatures);
    LineRenderer renderer(context(), scene);
    io::RgbaImage image;
    renderer.renderFrame(image, false);
    expectFourLevels("lines_four_level", image);
}

// The binned time series (§3.3.2.2): accumulation with direction fields and its
// post-processing; a streamlet may take another noise sample where the host rounds a step
// differently, so a few pixels differ by one sample's share.
TEST_F(LineRendererTest, BinnedTimeSeriesMatchesTheReference) {
    scene::Scene scene = smallScene(kBinnedSeries, kTwoFeatures);
    LineRenderer renderer(context(), scene);
    io::RgbaImage gpu, reference;
    const FrameReport report = renderer.renderFrame(gpu, false);
    renderer.renderReference(reference, 1);
    testing::expectImagesMatch("lines_binned_series", gpu, reference, 0.2, 0.005);
    expectFourLevels("lines_binned_series", gpu);
    bool series = false;
    for (const graph::PassTiming& pass : report.passes) series |= pass.name == "binned_series";
    EXPECT_TRUE(series);
}

TEST_F(LineRendererTest, ScatterplotAndHistogramMatchTheReference) {
    for (const auto& [name, lines] : {std::pair("scatterplot", kScatterplot), std::pair("histogram", kHistogram)}) {
        scene::Scene scene = smallScene(lines, kTwoFeatures);
        auto renderer = makeRenderer(context(), scene);
        io::RgbaImage gpu, reference;
        renderer->renderFrame(gpu, false);
        renderer->renderReference(reference, 1);
        testing::expectImagesMatch(name, gpu, reference, 1e-5, 1e-6);
        expectFourLevels(name, gpu);
    }
}

// Both ways of §3.4.3.5: focus and context blended before diffusion, or a pipeline each.
TEST_F(LineRendererTest, FocusBlendedBeforeDiffusionMatchesTheReference) {
    expectFrameMatchesReference("lines_focus_blend", R"({"view": "time_series", "axes": ["soot"], "margin": 4,
        "focus": {"column": "cluster", "range": [1, 1], "noise": "blend", "weight": 3},
        "diffusion": {"iterations": 16}, "noise_levels": 2, "d": 2})");
}

TEST_F(LineRendererTest, FocusWithItsOwnPipelineMatchesTheReference) {
    scene::Scene scene = smallScene(R"({"view": "time_series", "axes": ["soot"], "margin": 4,
        "focus": {"column": "cluster", "range": [1, 1], "noise": "separate", "weight": 2},
        "diffusion": {"iterations": 16}, "noise_levels": 2, "d": 2})");
    LineRenderer renderer(context(), scene);
    io::RgbaImage gpu, reference;
    const FrameReport report = renderer.renderFrame(gpu, true);
    renderer.renderReference(reference, 1);
    testing::expectImagesMatch("lines_focus_separate", gpu, reference, 0.02, 0.002);
    size_t focusImages = 0;
    for (const graph::DumpedImage& d : report.dumps) focusImages += d.resource.rfind("focus_", 0) == 0;
    EXPECT_GE(focusImages, 5u);  // the focus' own pyramid, noise and S
}

TEST_F(LineRendererTest, DumpHoldsTheTensorImage) {
    scene::Scene scene = smallScene(R"({"view": "time_series", "axes": ["soot"], "exact": true, "margin": 4,
        "diffusion": {"iterations": 2}, "noise_levels": 1})");
    LineRenderer renderer(context(), scene);
    EXPECT_EQ(renderer.binning().inputSegments, 4000u * 5u);
    io::RgbaImage image;
    const FrameReport report = renderer.renderFrame(image, true);
    bool found = false;
    for (const graph::DumpedImage& d : report.dumps) {
        if (d.pass != "resolve_tensor" || d.resource != "tensor") continue;
        found = true;
        ASSERT_EQ(d.texels.size(), size_t(96) * 72 * 4 * sizeof(float));
        const float* texels = reinterpret_cast<const float*>(d.texels.data());
        double lines = 0.0, trace = 0.0;
        for (size_t p = 0; p < size_t(96) * 72; ++p) lines += texels[4 * p + 3], trace += texels[4 * p] + texels[4 * p + 2];
        // RGBA = (Σvx², Σvx·vy, Σvy², L): vx² + vy² = 1 per line and pixel.
        EXPECT_NEAR(trace, lines, 1e-3 * lines);
        EXPECT_GT(lines, 4000.0 * 5 * 10);  // every curve crosses more than 10 pixels per step
    }
    EXPECT_TRUE(found);
}

// A similarity brush in the scene's tree: the soot curve of the planted fast-burning cells,
// sketched by its mean at every step. Every row carries its curve's DOI, the one the brush
// gives on its own (doi/similarity_brush.h; the planted perfusion curves test its precision),
// and the brush prefers the cells it was sketched from.
TEST_F(LineRendererTest, SimilarityBrushInTheTreeGivesEveryCurveItsDoi) {
    const lines::Table table = lines::generateSyntheticFilter({4000, 20, 2});
    std::vector<double> mean(table.steps, 0.0);
    size_t planted = 0;
    const std::vector<float>& soot = table.column("soot");
    const std::vector<float>& cluster = table.column("cluster");
    for (size_t i = 0; i < table.items; ++i) {
        if (cluster[i] != 1.0f) continue;
        ++planted;
        for (size_t s = 0; s < table.steps; ++s) mean[s] += soot[s * table.items + i];
    }
    doi::SimilarityTarget target{{}, doi::Comparison::Raw, doi::DistanceAggregation::Average};
    std::string points;
    for (size_t s = 0; s < table.steps; ++s) {
        target.points.emplace_back(float(s), float(mean[s] / double(planted)));
        points += (s ? ", [" : "[") + std::to_string(s) + ", " + std::to_string(target.points.back().second) + "]";
    }
    const std::string text = R"({"data": {"path": "gen:filter?cells=4000&steps=20&seed=2"}, "lines": )" + std::string(kTimeSeries) +
                             R"(, "doi": {"features": [{"criteria": [{"field": "soot", "inner": [0, 0.03], "outer": [0, 0.06],
        "similarity": {"target": [)" + points + R"(], "compare": "raw", "distance": "average"}}]}]}})";
    const scene::Scene scene = scene::parseScene(text, "similarity.json");
    const PlotData data = loadPlotData(context(), scene);
    ASSERT_EQ(data.doi.size(), table.rows);
    // The target as the scene file holds it (6 decimals).
    target = scene.doi.features[0].criteria[0].similarity.value();
    std::vector<float> times(table.steps);
    for (size_t s = 0; s < table.steps; ++s) times[s] = float(s);
    const std::vector<float> expected = doi::similarityDoi(target, 0.03f, 0.06f, times, soot, table.items);
    double inCluster = 0.0, elsewhere = 0.0;
    for (size_t i = 0; i < table.items; ++i) {
        for (size_t s = 0; s < table.steps; ++s) ASSERT_NEAR(data.doi[s * table.items + i].set, expected[i], 1e-6f) << i;
        (cluster[i] == 1.0f ? inCluster : elsewhere) += expected[i];
    }
    inCluster /= double(planted);
    elsewhere /= double(table.items - planted);
    EXPECT_GT(inCluster, 0.2);
    EXPECT_GT(inCluster, 2.0 * elsewhere);
}

// The views against stored images (made by `facetray render` of the same scenes;
// FACETRAY_UPDATE_GOLDEN=1 rewrites them: commit new images only with the reason they changed).
TEST_F(LineRendererTest, GoldenImagesOfTheViews) {
    const struct {
        const char* name;
        const char* lines;
        const char* extra;
    } views[] = {{"lines_parallel", kParallel, ""},
                 {"lines_time_series", kTimeSeries, ""},
                 {"lines_phase_space", kPhaseSpace, kPhaseColours},
                 {"lines_four_level", kFourLevelParallel, kTwoFeatures},
                 {"view_scatterplot", kScatterplot, kTwoFeatures},
                 {"view_histogram", kHistogram, kTwoFeatures},
                 {"lines_binned_series", kBinnedSeries, kTwoFeatures}};
    const char* update = std::getenv("FACETRAY_UPDATE_GOLDEN");
    for (const auto& view : views) {
        scene::Scene scene = smallScene(view.lines, view.extra);
        auto renderer = makeRenderer(context(), scene);
        io::RgbaImage image;
        renderer->renderFrame(image, false);
        const std::filesystem::path golden =
            std::filesystem::path(FACETRAY_SOURCE_DIR) / "tests/golden" / (std::string(view.name) + ".png");
        if (update && std::string(update) == "1") io::writeImage(golden, image);
        ASSERT_TRUE(std::filesystem::exists(golden)) << golden;
        testing::expectImagesMatch(std::string(view.name) + "_golden", image, io::readImage(golden), 3.0 / 255.0, 0.5 / 255.0);
    }
}

// Every cell of a real OpenFOAM run an item, its fields over the 21 written time steps.
TEST(MeshTable, CellFieldsOverTimeSteps) {
    const std::string source = std::string(FACETRAY_SHARED_DATA_DIR) + "/hotRoomDual";
    const mesh::Mesh mesh = loadMesh(source);
    const lines::Table table = meshTable(mesh, source, {"T", "U_mag", "T"});
    EXPECT_EQ(table.names, (std::vector<std::string>{"T", "U_mag"}));
    EXPECT_EQ(table.items, 10547u);
    ASSERT_EQ(table.steps, mesh.fields.timeSteps.size());
    EXPECT_EQ(table.steps, 21u);
    const mesh::FieldData last = mesh.fields.load(mesh, "T", mesh.fields.timeSteps.back());
    for (size_t cell = 0; cell < table.items; cell += 997)
        EXPECT_EQ(table.column("T")[(table.steps - 1) * table.items + cell], last.values[cell]);
    EXPECT_THROW(meshTable(mesh, source, {"nothing"}), std::runtime_error);
    EXPECT_THROW(meshTable(mesh, source, {"U"}), std::runtime_error);  // a vector: plot U_mag
}

TEST(LinePlotScene, BadSectionsAreClearErrors) {
    auto error = [](const std::string& lines) {
        try {
            smallScene(lines);
        } catch (const scene::SceneError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error(R"({"view": "pie", "axes": ["a"]})"),
              "small.json: key 'lines.view' must be \"parallel_coordinates\", \"time_series\", \"phase_space\", "
              "\"scatterplot\" or \"histogram\"");
    EXPECT_EQ(error(R"({"axes": ["a"], "diffusion": {"dt": 0.7}})"),
              "small.json: key 'lines.diffusion.dt' must lie in (0, 0.5] (the explicit stability bound)");
    EXPECT_EQ(error(R"({"axes": ["a"], "colour": 1})"), "small.json: key 'lines.colour' is not a known scene key");
    EXPECT_EQ(error(R"({"view": "time_series"})"), "small.json: key 'lines' must name its 'axes' (columns)");
    EXPECT_EQ(error(R"({"axes": ["a"], "focus": {"column": "a", "range": [0, 1], "noise": "both"}})"),
              "small.json: key 'lines.focus.noise' must be \"context\", \"blend\" or \"separate\"");
}

}  // namespace
}  // namespace facetray::job
