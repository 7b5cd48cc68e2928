// Golden images of the scenes in scenes/: rendered on lavapipe, compared with the PNGs
// in tests/golden within a tolerance. FACETRAY_UPDATE_GOLDEN=1 rewrites them (commit
// the new images only with the reason they changed).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "job/renderer.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"

namespace facetray::job {
namespace {

class GoldenImageTest : public testing::GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(GoldenImageTest, MatchesGolden) {
    const std::string name = GetParam();
    const std::filesystem::path source(FACETRAY_SOURCE_DIR);
    scene::Scene scene = scene::loadScene(source / "scenes" / (name + ".json"));
    auto renderer = makeRenderer(context(), scene);
    io::RgbaImage image;
    renderer->renderFrame(image, false);

    const std::filesystem::path golden = source / "tests" / "golden" / (name + ".png");
    const char* update = std::getenv("FACETRAY_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        io::writeImage(golden, image);
        GTEST_SKIP() << "rewrote " << golden;
    }
    ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing";
    // The golden is 8-bit opaque RGB: compare the render quantised the same way, allowing a few
    // steps per pixel and a fraction of a step on average for float differences.
    for (size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = i % 4 == 3 ? 1.0f : std::round(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f) / 255.0f;
    testing::expectImagesMatch("golden_" + name, image, io::readImage(golden), 3.0 / 255.0, 0.1 / 255.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenImageTest, ::testing::Values("marschner_lobb", "blobs_mip"));

}  // namespace
}  // namespace facetray::job
