// `facetray view` in a virtual X server (xvfb-run) on lavapipe: the window's picture, read
// back from the swapchain, is the picture `facetray render` writes for the same scene.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "support/image_compare.h"
#include "support/run_facetray.h"

namespace {

using facetray::testing::CommandResult;
using facetray::testing::runFacetray;

// The viewer under xvfb-run, with a 24-bit screen (its default is 8-bit).
CommandResult runViewer(const std::string& arguments) {
    return runFacetray("view " + arguments, std::string(FACETRAY_XVFB_RUN) + " -a -s '-screen 0 320x240x24'");
}

TEST(ViewerScreenshot, MatchesTheRenderOfTheSameScene) {
    const auto dir = facetray::testing::testOutputDir() / "viewer";
    std::filesystem::create_directories(dir);
    const std::string scene = std::string(FACETRAY_SOURCE_DIR) + "/scenes/gen_poly.json";
    const auto rendered = dir / "gen_poly.render.png";
    const auto shown = dir / "gen_poly.view.png";
    std::filesystem::remove(shown);

    CommandResult render = runFacetray("render " + scene + " --size 96x80 -o " + rendered.string());
    ASSERT_EQ(render.status, 0) << render.output;
    CommandResult view = runViewer(scene + " --size 96x80 --frames 2 --screenshot " + shown.string());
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

TEST(ViewerScreenshot, FramesNeedAScreenshotPath) {
    CommandResult view = runFacetray("view --frames 2");
    EXPECT_EQ(view.status, 1) << view.output;
    EXPECT_NE(view.output.find("--frames needs --screenshot"), std::string::npos) << view.output;
}

}  // namespace
