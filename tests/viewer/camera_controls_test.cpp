// The viewer's mouse interaction moves the scene camera as ParaView's trackball camera
// does: orbit keeps the distance to the focal point, pan keeps what was under the cursor
// under it, zoom divides the distance or the parallel scale.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "viewer/camera_controls.h"

namespace {

using facetray::scene::Camera;
using facetray::scene::Projection;

Camera obliqueCamera() {
    Camera camera;
    camera.position = {2.1f, 1.7f, 2.6f};
    camera.focal_point = {0.5f, 0.5f, 0.5f};
    camera.view_up = {0.0f, 1.0f, 0.0f};
    camera.view_angle_deg = 30.0f;
    return camera;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

// Pixel offset of a world point from the image centre, x right and y down, for a view
// width x height pixels.
glm::vec2 pixelOffset(const Camera& camera, const glm::vec3& point, uint32_t width, uint32_t height) {
    const glm::vec4 clip = camera.projectionMatrix(float(width) / float(height), 0.01f, 100.0f) *
                           camera.viewMatrix() * glm::vec4(point, 1.0f);
    return {clip.x / clip.w * float(width) * 0.5f, clip.y / clip.w * float(height) * 0.5f};
}

TEST(CameraControls, OrbitKeepsTheFocalPointAndDistance) {
    Camera camera = obliqueCamera();
    const float distance = glm::length(camera.position - camera.focal_point);
    facetray::viewer::orbit(camera, 37.0f, -21.0f, 200);
    expectNear(camera.focal_point, {0.5f, 0.5f, 0.5f}, 0.0f);
    EXPECT_NEAR(glm::length(camera.position - camera.focal_point), distance, 1e-5f);
    EXPECT_NO_THROW(camera.validate());
    EXPECT_GT(glm::length(camera.position - obliqueCamera().position), 0.1f);
}

TEST(CameraControls, HorizontalDragOfTheViewHeightTurnsHalfway) {
    Camera camera;
    camera.position = {0.0f, 0.0f, 3.0f};
    facetray::viewer::orbit(camera, 100.0f, 0.0f, 100);
    expectNear(camera.position, {0.0f, 0.0f, -3.0f}, 1e-5f);
    expectNear(camera.up(), {0.0f, 1.0f, 0.0f}, 1e-5f);
}

TEST(CameraControls, DraggingDownHalfTheHeightLooksFromAbove) {
    Camera camera;
    camera.position = {0.0f, 0.0f, 3.0f};
    facetray::viewer::orbit(camera, 0.0f, 50.0f, 100);
    expectNear(camera.position, {0.0f, 3.0f, 0.0f}, 1e-5f);
    expectNear(camera.forward(), {0.0f, -1.0f, 0.0f}, 1e-5f);
    // View-up turned with the camera, so the view is still well defined at the pole.
    EXPECT_NO_THROW(camera.validate());
    expectNear(camera.up(), {0.0f, 0.0f, -1.0f}, 1e-5f);
}

TEST(CameraControls, PanKeepsThePointUnderTheCursor) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera = obliqueCamera();
        camera.projection = projection;
        camera.parallel_scale = 0.8f;
        const glm::vec3 focal = camera.focal_point;
        const glm::vec3 forward = camera.forward();
        facetray::viewer::pan(camera, 12.0f, -7.0f, 160);
        const glm::vec2 moved = pixelOffset(camera, focal, 240, 160);
        EXPECT_NEAR(moved.x, 12.0f, 1e-3f);
        EXPECT_NEAR(moved.y, -7.0f, 1e-3f);
        expectNear(camera.forward(), forward, 1e-6f);
    }
}

TEST(CameraControls, ZoomDividesDistanceOrParallelScale) {
    Camera camera = obliqueCamera();
    const glm::vec3 offset = camera.position - camera.focal_point;
    facetray::viewer::zoom(camera, 2.0f);
    expectNear(camera.position - camera.focal_point, offset * 0.5f, 1e-6f);

    camera.projection = Projection::Orthographic;
    camera.parallel_scale = 0.8f;
    const glm::vec3 position = camera.position;
    facetray::viewer::zoom(camera, 0.5f);
    EXPECT_FLOAT_EQ(camera.parallel_scale, 1.6f);
    expectNear(camera.position, position, 0.0f);
}

}  // namespace
