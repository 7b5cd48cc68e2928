// The structured-brick marching pass against its C++ reference (the specification).
#include <gtest/gtest.h>

#include "job/structured_renderer.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "volume/procedural_fields.h"

namespace facetray::job {
namespace {

class StructuredMarchTest : public testing::GpuTest {
protected:
    static constexpr uint32_t kSize = 48;

    scene::Scene baseScene() {
        scene::Scene s;
        s.camera.position = {1.8f, 1.2f, 2.6f};
        s.camera.focal_point = {0, 0, 0};
        s.camera.view_angle_deg = 35.0f;
        s.cameraGiven = true;
        s.transfer.colors = {{0.0f, {0.1f, 0.2f, 0.9f}}, {0.5f, {0.9f, 0.9f, 0.8f}}, {1.0f, {0.9f, 0.1f, 0.1f}}};
        s.transfer.opacity = {{0.0f, 0.0f}, {1.0f, 0.6f}};
        s.transfer.s_min = 0.0f;
        s.transfer.s_max = 1.0f;
        s.transfer.unit_distance = 0.3f;
        s.render.width = kSize;
        s.render.height = kSize;
        s.render.background = {0.05f, 0.1f, 0.15f};
        s.render.step = 0.02f;
        return s;
    }

    io::RgbaImage gpuImage(const scene::Scene& s, const volume::ScalarGrid& grid, size_t maxBrickVoxels = size_t(1) << 24) {
        StructuredRenderer renderer(context(), s, grid, maxBrickVoxels);
        io::RgbaImage image;
        renderer.renderFrame(image, false);
        return image;
    }

    io::RgbaImage referenceImage(const scene::Scene& s, const volume::ScalarGrid& grid) {
        auto pixels = volume::renderGridReference(grid, s.camera, s.transfer, marchSettings(s, defaultGridStep(grid)), s.render.width,
                                                  s.render.height, 2);
        io::RgbaImage image{s.render.width, s.render.height, {}};
        for (const glm::vec4& p : pixels) image.pixels.insert(image.pixels.end(), {p.r, p.g, p.b, p.a});
        return image;
    }

    void expectMatchesReference(const std::string& name, const scene::Scene& s, const volume::ScalarGrid& grid) {
        io::RgbaImage reference = referenceImage(s, grid);
        // The image must not be trivially empty, or the comparison proves nothing.
        double coverage = 0.0;
        for (size_t i = 3; i < reference.pixels.size(); i += 4) coverage += reference.pixels[i];
        ASSERT_GT(coverage, 0.05 * kSize * kSize) << name << ": the reference image is almost empty";
        testing::expectImagesMatch(name, gpuImage(s, grid), reference, 2e-4, 2e-5);
    }
};

TEST_F(StructuredMarchTest, PerspectiveMatchesReference) {
    expectMatchesReference("march_perspective", baseScene(), volume::sampleMarschnerLobb(glm::uvec3(24)));
}

TEST_F(StructuredMarchTest, OrthographicMatchesReference) {
    scene::Scene s = baseScene();
    s.camera.projection = scene::Projection::Orthographic;
    s.camera.parallel_scale = 1.3f;
    expectMatchesReference("march_orthographic", s, volume::sampleGaussianBlobs(glm::uvec3(20), volume::randomGaussianBlobs(6, 3)));
}

TEST_F(StructuredMarchTest, MaximumIntensityMatchesReference) {
    scene::Scene s = baseScene();
    s.render.mode = scene::CompositeMode::MaximumIntensity;
    expectMatchesReference("march_mip", s, volume::sampleMarschnerLobb(glm::uvec3(20)));
}

TEST_F(StructuredMarchTest, SharpOpaqueBandMatchesReference) {
    scene::Scene s = baseScene();
    s.transfer.opacity = {{0.0f, 0.0f}, {0.49f, 0.0f}, {0.5f, 1.0f}, {0.51f, 0.0f}, {1.0f, 0.0f}};
    s.transfer.unit_distance = 0.01f;
    expectMatchesReference("march_sharp_band", s, volume::sampleMarschnerLobb(glm::uvec3(24)));
}

TEST_F(StructuredMarchTest, ManyBricksComposeLikeOne) {
    scene::Scene s = baseScene();
    const volume::ScalarGrid grid = volume::sampleGaussianBlobs(glm::uvec3(24), volume::randomGaussianBlobs(8, 5));
    io::RgbaImage whole = gpuImage(s, grid);
    // 24^3 split into bricks of at most 2000 voxels: 8+ bricks marched front to back.
    ASSERT_GE(volume::splitGrid(grid, 2000).size(), 8u);
    testing::expectImagesMatch("march_bricked", gpuImage(s, grid, 2000), whole, 1e-4, 1e-5);
}

}  // namespace
}  // namespace facetray::job
