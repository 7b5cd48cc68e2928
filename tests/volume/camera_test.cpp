#include <gtest/gtest.h>

#include <cmath>

#include "scene/camera.h"

using facetray::scene::Camera;
using facetray::scene::Projection;
using facetray::scene::Ray;

namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

Camera lookingDownZ(Projection projection) {
    Camera camera;
    camera.position = {0.0f, 0.0f, 5.0f};
    camera.focal_point = {0.0f, 0.0f, 0.0f};
    camera.view_up = {0.0f, 1.0f, 0.0f};
    camera.view_angle_deg = 90.0f;
    camera.projection = projection;
    camera.parallel_scale = 2.0f;
    return camera;
}

}  // namespace

TEST(Camera, ViewFrameOrthogonalisesViewUp) {
    Camera camera = lookingDownZ(Projection::Perspective);
    camera.view_up = {0.0f, 1.0f, 1.0f};  // tilted towards the view direction
    expectNear(camera.forward(), {0.0f, 0.0f, -1.0f});
    expectNear(camera.right(), {1.0f, 0.0f, 0.0f});
    expectNear(camera.up(), {0.0f, 1.0f, 0.0f});
}

TEST(Camera, PerspectiveRaysGoThroughPixelCentresTopRowFirst) {
    const Camera camera = lookingDownZ(Projection::Perspective);
    const Ray centre = camera.rayForPixel(1, 1, 3, 3);
    expectNear(centre.origin, camera.position);
    expectNear(centre.direction, {0.0f, 0.0f, -1.0f});
    // 90 degrees: the image plane at distance 1 spans [-1, 1]; pixel (0, 0) of a 2x2
    // image has its centre at (-0.5, +0.5), up at the top.
    const Ray corner = camera.rayForPixel(0, 0, 2, 2);
    expectNear(corner.direction, glm::normalize(glm::vec3(-0.5f, 0.5f, -1.0f)));
    // Wider images widen the horizontal angle only.
    const Ray wide = camera.rayForPixel(0, 0, 4, 2);
    expectNear(wide.direction, glm::normalize(glm::vec3(-1.5f, 0.5f, -1.0f)));
}

TEST(Camera, OrthographicRaysAreParallelAndSpanTheParallelScale) {
    const Camera camera = lookingDownZ(Projection::Orthographic);
    // Half height 2, half width 4, pixels of size 2.
    const Ray top_left = camera.rayForPixel(0, 0, 4, 2);
    expectNear(top_left.origin, {-3.0f, 1.0f, 5.0f});
    expectNear(top_left.direction, {0.0f, 0.0f, -1.0f});
    const Ray bottom_right = camera.rayForPixel(3, 1, 4, 2);
    expectNear(bottom_right.origin, {3.0f, -1.0f, 5.0f});
    expectNear(bottom_right.direction, {0.0f, 0.0f, -1.0f});
}

// A point on a pixel's ray projects through view * projection onto that pixel's centre
// in Vulkan NDC (y down): rays and raster matrices address the same pixels.
TEST(Camera, RaysAgreeWithViewAndProjectionMatrices) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera;
        camera.position = {3.0f, 2.0f, 6.0f};
        camera.focal_point = {0.5f, -0.5f, 0.0f};
        camera.view_up = {0.2f, 1.0f, 0.1f};
        camera.view_angle_deg = 40.0f;
        camera.parallel_scale = 1.5f;
        camera.projection = projection;
        const uint32_t width = 64, height = 48;
        const glm::mat4 clip_from_world =
            camera.projectionMatrix(float(width) / float(height), 0.1f, 100.0f) * camera.viewMatrix();
        for (uint32_t py : {0u, 17u, 47u})
            for (uint32_t px : {0u, 30u, 63u}) {
                const Ray ray = camera.rayForPixel(px, py, width, height);
                const glm::vec4 clip = clip_from_world * glm::vec4(ray.origin + 4.0f * ray.direction, 1.0f);
                const glm::vec3 ndc = glm::vec3(clip) / clip.w;
                EXPECT_NEAR(ndc.x, (float(px) + 0.5f) / float(width) * 2.0f - 1.0f, 1e-5f);
                EXPECT_NEAR(ndc.y, (float(py) + 0.5f) / float(height) * 2.0f - 1.0f, 1e-5f);
                EXPECT_GT(ndc.z, 0.0f);
                EXPECT_LT(ndc.z, 1.0f);
            }
    }
}

TEST(Camera, FrameBoundsKeepsDirectionUpAndAngleAndFitsTheBox) {
    Camera camera;
    camera.position = {1.0f, 1.0f, 1.0f};
    camera.focal_point = {0.0f, 0.0f, 0.0f};
    camera.view_up = {0.0f, 0.0f, 1.0f};
    camera.view_angle_deg = 30.0f;
    const glm::vec3 direction = camera.forward(), up = camera.up();
    const glm::vec3 box_min(10.0f, -2.0f, 0.0f), box_max(14.0f, 2.0f, 3.0f);
    camera.frameBounds(box_min, box_max);
    expectNear(camera.forward(), direction);
    expectNear(camera.up(), up);
    EXPECT_EQ(camera.view_angle_deg, 30.0f);
    expectNear(camera.focal_point, 0.5f * (box_min + box_max));
    const float radius = 0.5f * glm::length(box_max - box_min);
    EXPECT_NEAR(camera.parallel_scale, radius, 1e-5f);
    // The bounding sphere touches the view cone.
    EXPECT_NEAR(glm::length(camera.focal_point - camera.position) * std::sin(glm::radians(15.0f)), radius, 1e-4f);
    const glm::mat4 clip_from_world = camera.projectionMatrix(1.0f, 0.01f, 1000.0f) * camera.viewMatrix();
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? box_max.x : box_min.x, (corner & 2) ? box_max.y : box_min.y,
                          (corner & 4) ? box_max.z : box_min.z);
        const glm::vec4 clip = clip_from_world * glm::vec4(p, 1.0f);
        EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
        EXPECT_LE(std::abs(clip.y / clip.w), 1.0f);
    }
}

TEST(Camera, ValidateRejectsDegenerateCameras) {
    Camera coincident = lookingDownZ(Projection::Perspective);
    coincident.focal_point = coincident.position;
    EXPECT_THROW(coincident.validate(), std::invalid_argument);
    Camera parallel_up = lookingDownZ(Projection::Perspective);
    parallel_up.view_up = {0.0f, 0.0f, 2.0f};
    EXPECT_THROW(parallel_up.validate(), std::invalid_argument);
    Camera flat = lookingDownZ(Projection::Perspective);
    flat.view_angle_deg = 180.0f;
    EXPECT_THROW(flat.validate(), std::invalid_argument);
    Camera no_scale = lookingDownZ(Projection::Orthographic);
    no_scale.parallel_scale = 0.0f;
    EXPECT_THROW(no_scale.validate(), std::invalid_argument);
    EXPECT_NO_THROW(lookingDownZ(Projection::Orthographic).validate());
}
