// Renderer::setCamera, as the viewer uses it to orbit without rebuilding: a renderer built for
// camera A and moved to camera B renders what a renderer built for B renders, for every kind
// of renderer (structured, unstructured, hybrid with resampled bricks, splats, view layout).
#include <gtest/gtest.h>

#include "job/renderer.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "support/project_scene.h"

namespace facetray::job {
namespace {

class CameraChangeTest : public testing::GpuTest {
protected:
    scene::Scene load(const std::string& name, uint32_t width, uint32_t height) {
        return testing::projectScene(name, data_, width, height);
    }

    std::optional<std::string> data_;  // another data set for the scene (camera re-framed)

    // `moved` is the scene's camera changed by `move`; both are rendered after the renderer
    // of the original camera has drawn one frame.
    template <typename Move>
    void expectMovedEqualsFresh(const std::string& name, uint32_t width, uint32_t height, Move&& move) {
        scene::Scene original = load(name, width, height);
        std::unique_ptr<Renderer> renderer = makeRenderer(context(), original);
        io::RgbaImage before;
        renderer->renderFrame(before, false);

        scene::Scene moved = load(name, width, height);
        auto fresh = makeRenderer(context(), moved);  // fills in the camera the scene left open
        move(moved.camera);
        fresh = makeRenderer(context(), moved);
        io::RgbaImage expected;
        fresh->renderFrame(expected, false);

        renderer->setCamera(moved.camera);
        io::RgbaImage actual;
        renderer->renderFrame(actual, false);
        testing::expectImagesMatch("camera_change_" + name, actual, expected, 1e-5, 1e-7);
        // The move must show, or the comparison proves nothing.
        EXPECT_GT(testing::compareImages(before, actual, 0.02).pixelsOver, size_t(width) * height / 50) << name;
    }
};

// A quarter turn about the view-up through the focal point.
void orbitQuarter(scene::Camera& camera) {
    const glm::vec3 offset = camera.position - camera.focal_point;
    const glm::vec3 up = glm::normalize(camera.view_up);
    const glm::vec3 along = up * glm::dot(offset, up);
    const glm::vec3 across = offset - along;
    camera.position = camera.focal_point + along + glm::cross(up, across);
}

TEST_F(CameraChangeTest, StructuredVolume) { expectMovedEqualsFresh("marschner_lobb.json", 48, 40, orbitQuarter); }

TEST_F(CameraChangeTest, PolyhedralMesh) {
    data_ = "gen:poly?cells=3000";  // small, for a quick test
    expectMovedEqualsFresh("gen_poly.json", 48, 40, orbitQuarter);
}

TEST_F(CameraChangeTest, HybridBricksUnderABudget) { expectMovedEqualsFresh("hotroom_budget.json", 48, 40, orbitQuarter); }

TEST_F(CameraChangeTest, SplatOverview) { expectMovedEqualsFresh("hotroom_splat_overview.json", 48, 40, orbitQuarter); }

// Far away the cells shrink below a pixel: bricks switch to constant sampling and are
// re-classified.
TEST_F(CameraChangeTest, ZoomingOutSwitchesBricksToConstantSampling) {
    expectMovedEqualsFresh("hotroom_temperature.json", 16, 16, [](scene::Camera& camera) {
        camera.position = camera.focal_point + 6.0f * (camera.position - camera.focal_point);
    });
}

}  // namespace
}  // namespace facetray::job
