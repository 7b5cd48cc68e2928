// A scene of several views (its `views` section) rendered side by side into one image: the
// volume view of a mesh and its scatterplot and histogram, all of one feature tree.
#include <gtest/gtest.h>

#include "job/renderer.h"
#include "doi/view_doi.h"
#include "job/view_layout_renderer.h"
#include "scene/scene.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"

namespace facetray::job {
namespace {

const char* kViews = R"({"data": {"path": "gen:hexbox", "field": "pressure", "time": 2},
  "doi": {"features": [
    {"criteria": [{"field": "pressure", "inner": [100025, 100060], "outer": [100015, 100060]},
                  {"field": "velocity", "inner": [0, 0.4], "outer": [0, 0.6]}]},
    {"criteria": [{"field": "pressure", "inner": [99990, 100005]}]}]},
  "views": ["volume",
            {"lines": {"view": "scatterplot", "axes": ["pressure", "velocity_mag"], "time_steps": "rendered", "margin": 3,
                       "view_criterion": {"feature": 0, "criteria": [0]}}},
            {"lines": {"view": "histogram", "axes": ["pressure"], "bins": 16, "time_steps": "rendered", "margin": 3}}],
  "render": {"size": [64, 48]}})";

class ViewLayoutTest : public testing::GpuTest {};

io::RgbaImage tile(const io::RgbaImage& image, uint32_t x, uint32_t width) {
    io::RgbaImage out;
    out.width = width;
    out.height = image.height;
    for (uint32_t row = 0; row < image.height; ++row) {
        const auto begin = image.pixels.begin() + (size_t(row) * image.width + x) * 4;
        out.pixels.insert(out.pixels.end(), begin, begin + size_t(width) * 4);
    }
    return out;
}

TEST_F(ViewLayoutTest, ViewsSideBySideAsEachAlone) {
    scene::Scene scene = scene::parseScene(kViews, "views.json");
    ASSERT_EQ(scene.views.size(), 3u);
    auto renderer = makeRenderer(context(), scene);
    io::RgbaImage image;
    const FrameReport report = renderer->renderFrame(image, false);
    ASSERT_EQ(image.width, 3u * 64u);
    ASSERT_EQ(image.height, 48u);
    bool volumePass = false, histogramPass = false;
    for (const graph::PassTiming& pass : report.passes) {
        volumePass |= pass.name.rfind("view0_", 0) == 0;
        histogramPass |= pass.name == "view2_finish_lines";
    }
    EXPECT_TRUE(volumePass);
    EXPECT_TRUE(histogramPass);
    for (size_t i = 0; i < 3; ++i) {
        scene::Scene single = viewScene(scene, i);
        auto alone = makeRenderer(context(), single);
        io::RgbaImage expected;
        alone->renderFrame(expected, false);
        const io::RgbaImage part = tile(image, uint32_t(i) * 64u, 64u);
        testing::expectImagesMatch("views_tile" + std::to_string(i), part, expected, 1e-6, 1e-7);
        size_t drawn = 0;
        for (size_t p = 0; p < part.pixels.size() / 4; ++p)
            drawn += part.pixels[4 * p] + part.pixels[4 * p + 1] + part.pixels[4 * p + 2] > 0.05f;
        EXPECT_GT(drawn, part.pixels.size() / 4 / 20) << "view " << i << " is nearly empty";
    }
}

// Brushes drawn in views: a smooth rectangle in a scatterplot (feature 0) and a binary
// interval in a histogram (a new feature 1), entries of the one tree that both views colour.
const char* kBrushed = R"({"data": {"path": "gen:filter?cells=3000&steps=4&seed=5"},
  "views": [{"lines": {"view": "scatterplot", "axes": ["z", "r"], "margin": 2,
                       "brushes": [{"x": {"inner": [0, 0.3], "outer": [0, 0.4]}, "y": {"inner": [0.2, 0.6], "outer": [0.1, 0.7]}}]}},
            {"lines": {"view": "histogram", "axes": ["soot"], "bins": 20, "margin": 2,
                       "brushes": [{"feature": 1, "inner": [0.05, 0.2]}]}},
            {"lines": {"view": "parallel_coordinates", "axes": ["z", "r", "soot"], "margin": 2, "bins": 32,
                       "brushes": [{"feature": 0, "axis": "soot", "inner": [0, 0.9], "outer": [0, 1.2]}],
                       "diffusion": {"iterations": 8}, "noise_levels": 1, "d": 1}}],
  "render": {"size": [64, 48]}})";

TEST(ViewBrushes, BecomeCriteriaTheirViewsOwn) {
    const scene::Scene scene = scene::parseScene(kBrushed, "brushed.json");
    ASSERT_EQ(scene.doi.features.size(), 2u);
    const doi::Feature& rectangle = scene.doi.features[0];
    ASSERT_EQ(rectangle.criteria.size(), 3u);  // x and y of the rectangle, then the axis brush
    EXPECT_EQ(rectangle.criteria[0].field, "z");
    EXPECT_EQ(rectangle.criteria[1].field, "r");
    EXPECT_EQ(rectangle.criteria[2].field, "soot");
    EXPECT_FLOAT_EQ(rectangle.criteria[1].brush.outerLo, 0.1f);
    ASSERT_EQ(scene.doi.features[1].criteria.size(), 1u);
    const doi::RangeBrush& binary = scene.doi.features[1].criteria[0].brush;
    EXPECT_EQ(binary.outerLo, binary.innerLo);
    EXPECT_EQ(binary.outerHi, binary.innerHi);
    ASSERT_TRUE(scene.views[0]->viewCriterion && scene.views[1]->viewCriterion && scene.views[2]->viewCriterion);
    EXPECT_EQ(scene.views[0]->viewCriterion->criteria, (std::vector<uint32_t>{0, 1}));
    EXPECT_EQ(scene.views[1]->viewCriterion->feature, 1u);
    EXPECT_EQ(scene.views[2]->viewCriterion->criteria, (std::vector<uint32_t>{2}));
    // The rectangle: 1 inside the inner one, 0 outside the outer one, a ramp between.
    const std::vector<std::vector<float>> columns = {{0.1f, 0.35f, 0.1f, 0.5f}, {0.4f, 0.4f, 0.65f, 0.4f},
                                                     {0.5f, 0.5f, 0.5f, 0.5f}, {0.1f, 0.1f, 0.1f, 0.1f}};
    const doi::ViewDoi doi = doi::evaluateViewDoi(scene.doi, columns, scene.views[0]->viewCriterion);
    EXPECT_FLOAT_EQ(doi.criterion[0], 1.0f);
    EXPECT_NEAR(doi.criterion[1], 0.5f, 1e-5f);
    EXPECT_NEAR(doi.criterion[2], 0.5f, 1e-5f);
    EXPECT_FLOAT_EQ(doi.criterion[3], 0.0f);
}

TEST_F(ViewLayoutTest, BrushesShowInEveryView) {
    scene::Scene scene = scene::parseScene(kBrushed, "brushed.json");
    auto renderer = makeRenderer(context(), scene);
    io::RgbaImage image, reference;
    renderer->renderFrame(image, false);
    renderer->renderReference(reference, 1);
    testing::expectImagesMatch("views_brushed", image, reference, 0.02, 0.002);
    // Each view shows its own feature in red and the other feature in green.
    for (uint32_t i = 0; i < 3; ++i) {
        const io::RgbaImage part = tile(image, i * 64u, 64u);
        size_t red = 0, green = 0;
        for (size_t p = 0; p < part.pixels.size() / 4; ++p) {
            const float r = part.pixels[4 * p], g = part.pixels[4 * p + 1], b = part.pixels[4 * p + 2];
            red += r > 1.5f * g && r > 1.5f * b && r > 0.1f;
            green += g > 1.3f * r && g > 1.3f * b && g > 0.1f;
        }
        EXPECT_GT(red, 5u) << "view " << i;
        EXPECT_GT(green, 5u) << "view " << i;
    }
}

TEST(ViewLayoutScene, BadViewsAreClearErrors) {
    auto error = [](const std::string& text) {
        try {
            scene::parseScene(text, "views.json");
        } catch (const scene::SceneError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error(R"({"data": {"path": "gen:hexbox"}, "views": ["volume", "pie"]})"),
              "views.json: key 'views[1]' must be \"volume\" or {\"lines\": {...}}");
    EXPECT_EQ(error(R"({"data": {"path": "gen:hexbox"}, "views": []})"),
              "views.json: key 'views' must be a non-empty array of \"volume\" or {\"lines\": {...}}");
    EXPECT_EQ(error(R"({"data": {"path": "gen:hexbox"}, "lines": {"axes": ["a", "b"]}, "views": ["volume"]})"),
              "views.json: key 'views' and 'lines' both say what to draw; put the line plot into 'views'");
    EXPECT_EQ(error(R"({"data": {"path": "gen:hexbox"}, "views": [{"lines": {"axes": ["a"], "time_steps": "some"}}]})"),
              "views.json: key 'views[0].lines.time_steps' must be \"all\" or \"rendered\"");
    EXPECT_EQ(error(R"({"data": {"path": "gen:hexbox"}, "views": [{"lines": {"axes": ["a", "b"],
                       "brushes": [{"axis": "c", "inner": [0, 1]}]}}]})"),
              "views.json: key 'views[0].lines.brushes[0].axis' must be one of the view's axes");
    EXPECT_EQ(error(R"({"data": {"path": "gen:hexbox"}, "views": [{"lines": {"axes": ["a", "b"],
                       "brushes": [{"axis": "a", "inner": [0, 1]}], "view_criterion": {"feature": 0}}}]})"),
              "views.json: key 'views[0].lines.brushes' and 'view_criterion' both say which criteria the view owns; keep one");
    EXPECT_EQ(error(R"({"data": {"path": "gen:hexbox"}, "views": [{"lines": {"axes": ["a", "b"],
                       "brushes": [{"axis": "a", "inner": [0, 1]}, {"feature": 1, "axis": "b", "inner": [0, 1]}]}}]})"),
              "views.json: key 'views[0].lines.brushes' must all belong to one feature (a view owns criteria of one feature)");
}

}  // namespace
}  // namespace facetray::job
