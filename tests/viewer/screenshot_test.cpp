// `facetray view` in a virtual X server (xvfb-run) on lavapipe: the window's picture, read
// back from the swapchain, is the picture `facetray render` writes for the same scene.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "viewer_run.h"

namespace {

using facetray::testing::CommandResult;
using facetray::testing::runFacetray;
using facetray::testing::runViewer;

TEST(ViewerScreenshot, MatchesTheRenderOfTheSameScene) {
    const auto dir = facetray::testing::testOutputDir() / "viewer";
    std::filesystem::create_directories(dir);
    const std::string scene = std::string(FACETRAY_SOURCE_DIR) + "/scenes/gen_poly.json";
    const auto rendered = dir / "gen_poly.render.png";
    const auto shown = dir / "gen_poly.view.png";
    std::filesystem::remove(shown);

    CommandResult render = runFacetray("render " + scene + " --size 96x80 -o " + rendered.string());
    ASSERT_EQ(render.status, 0) << render.output;
    CommandResult view = runViewer(scene + " --size 96x80 --no-widgets --frames 2 --screenshot " + shown.string());
    ASSERT_EQ(view.status, 0) << view.output;
    EXPECT_EQ(view.output.find("validation"), std::string::npos) << view.output;

    const facetray::io::RgbaImage expected = facetray::io::readImage(rendered);
    const facetray::io::RgbaImage actual = facetray::io::readImage(shown);
    // Both are the same frame quantised the same way; one step of 8 bits allows for a
    // float rounding on either side of a quantisation boundary.
    facetray::testing::expectImagesMatch("viewer_gen_poly", actual, expected, 1.5 / 255.0, 0.05 / 255.0);
    // Not a window of background only: the data covers a good part of the picture.
    facetray::io::RgbaImage background = actual;
    for (size_t p = 0; p < background.pixels.size(); ++p) background.pixels[p] = actual.pixels[p % 4];  // the corner
    const auto covered = facetray::testing::compareImages(actual, background, 2.0 / 255.0);
    EXPECT_GT(covered.pixelsOver, size_t(actual.width) * actual.height / 20);
}

// The widgets are drawn over the picture (Dear ImGui in the swapchain's render pass) without a
// validation message; where no widget lies the picture is the render's.
TEST(ViewerScreenshot, WidgetsDrawOverThePicture) {
    const auto dir = facetray::testing::viewerOutputDir();
    const std::string scene =
        facetray::testing::writeTestFile("widgets.json", facetray::testing::smallScene("gen_poly.json")).string();
    const auto plain = dir / "gen_poly.plain.png";
    const auto widgets = dir / "gen_poly.widgets.png";
    CommandResult a = runViewer(scene + " --size 240x180 --no-widgets --screenshot " + plain.string());
    ASSERT_EQ(a.status, 0) << a.output;
    // Dear ImGui sizes its windows in the first frame and draws them from the second.
    CommandResult b = runViewer(scene + " --size 240x180 --frames 2 --screenshot " + widgets.string());
    ASSERT_EQ(b.status, 0) << b.output;
    EXPECT_EQ(b.output.find("validation"), std::string::npos) << b.output;
    const facetray::io::RgbaImage without = facetray::io::readImage(plain);
    const facetray::io::RgbaImage with = facetray::io::readImage(widgets);
    const auto difference = facetray::testing::compareImages(with, without, 2.0 / 255.0);
    EXPECT_GT(difference.pixelsOver, size_t(with.width) * with.height / 20) << "no widgets drawn";
    EXPECT_LT(difference.pixelsOver, size_t(with.width) * with.height) << "the picture is gone";
}

TEST(ViewerScreenshot, FramesNeedAScreenshotPath) {
    CommandResult view = runFacetray("view --frames 2");
    EXPECT_EQ(view.status, 1) << view.output;
    EXPECT_NE(view.output.find("--frames needs --screenshot"), std::string::npos) << view.output;
}

}  // namespace
