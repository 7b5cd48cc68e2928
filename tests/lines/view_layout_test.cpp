// A scene of several views (its `views` section) rendered side by side into one image: the
// volume view of a mesh and its scatterplot and histogram, all of one feature tree.
#include <gtest/gtest.h>

#include "job/renderer.h"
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
}

}  // namespace
}  // namespace facetray::job
