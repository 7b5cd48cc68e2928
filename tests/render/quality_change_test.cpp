// Renderer::setQuality, as the viewer uses it while the camera moves (thesis §2.3.3.2): a
// renderer switched to low quality renders what a renderer built at low quality renders, and
// switched back what one built at high quality renders, from the same bricks.
#include <gtest/gtest.h>

#include "job/renderer.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "support/project_scene.h"

namespace facetray::job {
namespace {

class QualityChangeTest : public testing::GpuTest {
protected:
    scene::Scene load(const std::string& name, scene::Quality quality) {
        scene::Scene s = testing::projectScene(name, data_, 48u, 40u);
        s.render.quality = quality;
        if (sampling_) s.render.sampling = *sampling_;
        return s;
    }

    io::RgbaImage freshFrame(const std::string& name, scene::Quality quality) {
        scene::Scene s = load(name, quality);
        std::unique_ptr<Renderer> renderer = makeRenderer(context(), s);
        io::RgbaImage image;
        renderer->renderFrame(image, false);
        return image;
    }

    void expectSwitchedEqualsFresh(const std::string& name) {
        scene::Scene high = load(name, scene::Quality::High);
        std::unique_ptr<Renderer> renderer = makeRenderer(context(), high);
        const MemoryReport before = renderer->memory();
        io::RgbaImage highFirst, low, highAgain;
        renderer->renderFrame(highFirst, false);

        renderer->setQuality(scene::Quality::Low);
        renderer->renderFrame(low, false);
        const io::RgbaImage expectedLow = freshFrame(name, scene::Quality::Low);
        testing::expectImagesMatch("quality_low_" + name, low, expectedLow, 1e-5, 1e-7);
        ASSERT_EQ(low.width, highFirst.width);  // shown at the size asked for
        // Half the resolution must show, or the comparison proves nothing.
        EXPECT_GT(testing::compareImages(highFirst, low, 0.02).pixelsOver, size_t(48) * 40 / 50) << name;
        // The same bricks: the budget holds, nothing more became resident.
        const MemoryReport after = renderer->memory();
        EXPECT_EQ(after.residentBytes, before.residentBytes) << name;
        if (after.budgetBytes > 0) {
            EXPECT_LE(after.residentBytes, after.budgetBytes) << name;
        }

        renderer->setQuality(scene::Quality::High);
        renderer->renderFrame(highAgain, false);
        testing::expectImagesMatch("quality_high_" + name, highAgain, highFirst, 1e-5, 1e-7);
    }

    std::optional<std::string> data_;        // another data set for the scene
    std::optional<scene::Sampling> sampling_;  // another sampling mode
};

TEST_F(QualityChangeTest, PolyhedralMeshMeanValue) {
    data_ = "gen:poly?cells=3000";  // small, for a quick test
    sampling_ = scene::Sampling::MeanValue;  // low quality samples linear
    expectSwitchedEqualsFresh("gen_poly.json");
}

TEST_F(QualityChangeTest, HybridBricksUnderABudget) { expectSwitchedEqualsFresh("hotroom_budget.json"); }

// A structured volume has no cheaper picture: both qualities render alike.
TEST_F(QualityChangeTest, StructuredVolumeIgnoresIt) {
    scene::Scene s = load("marschner_lobb.json", scene::Quality::High);
    std::unique_ptr<Renderer> renderer = makeRenderer(context(), s);
    io::RgbaImage high, low;
    renderer->renderFrame(high, false);
    renderer->setQuality(scene::Quality::Low);
    renderer->renderFrame(low, false);
    testing::expectImagesMatch("quality_structured", low, high, 0.0, 0.0);
    testing::expectImagesMatch("quality_structured_fresh", freshFrame("marschner_lobb.json", scene::Quality::Low), high,
                               0.0, 0.0);
}

}  // namespace
}  // namespace facetray::job
