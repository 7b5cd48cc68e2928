// The scene camera, in vtkCamera's conventions: position, focal point, view-up and a
// vertical view angle in degrees, or an orthographic projection whose parallel scale is
// half the view height. Images are addressed with row 0 at the top (the camera's up).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace facetray::scene {

enum class Projection : uint32_t { Perspective = 0, Orthographic = 1 };

struct Ray {
    glm::vec3 origin;
    glm::vec3 direction;  // unit length
};

// The camera reduced to what a ray generator needs for one image size. C++ and
// shaders/include/camera.glsl build identical rays from it; every member is a vec4, so
// the layout is the same under std140, std430 and C++ (80 bytes).
//   pixel centre (px, py) -> plane = corner + (px + 0.5) * pixel_dx + (py + 0.5) * pixel_dy
//   perspective:  origin = eye,          direction = normalize(plane)
//   orthographic: origin = eye + plane,  direction = forward
// For perspective, corner includes the forward vector (the image plane lies at distance
// 1); for orthographic it is the offset of the top-left image corner from the eye.
struct PackedCamera {
    glm::vec4 eye;       // xyz: position; w: 0 perspective, 1 orthographic
    glm::vec4 forward;   // xyz: unit view direction; w: 0
    glm::vec4 corner;    // xyz: top-left image corner (see above); w: 0
    glm::vec4 pixel_dx;  // xyz: one pixel to the right; w: 0
    glm::vec4 pixel_dy;  // xyz: one pixel down; w: 0
};
static_assert(sizeof(PackedCamera) == 80);

// The ray through the centre of pixel (px, py), row 0 at the top. Float arithmetic in
// the same order as camera.glsl's cameraRay().
Ray packedCameraRay(const PackedCamera& camera, uint32_t px, uint32_t py);

struct Camera {
    glm::vec3 position{0.0f, 0.0f, 1.0f};
    glm::vec3 focal_point{0.0f};
    glm::vec3 view_up{0.0f, 1.0f, 0.0f};
    float view_angle_deg = 30.0f;  // vertical, perspective only
    Projection projection = Projection::Perspective;
    float parallel_scale = 1.0f;  // half the view height, orthographic only

    // Unit vectors of the view frame; up is view_up made orthogonal to the view
    // direction, as vtkCamera::OrthogonalizeViewUp does.
    glm::vec3 forward() const;
    glm::vec3 right() const;
    glm::vec3 up() const;

    // Throws std::invalid_argument when the camera cannot form a view (position on the
    // focal point, view-up parallel to the view direction, angle or scale out of range).
    void validate() const;

    // World to eye space (right-handed, looking down -z), as glm::lookAt.
    glm::mat4 viewMatrix() const;
    // Eye to Vulkan clip space: NDC x to the right, y downwards (row 0 at the top, the
    // same pixels rayForPixel addresses), depth 0 at near and 1 at far.
    glm::mat4 projectionMatrix(float aspect, float near_plane, float far_plane) const;

    PackedCamera packed(uint32_t width, uint32_t height) const;
    Ray rayForPixel(uint32_t px, uint32_t py, uint32_t width, uint32_t height) const;

    // Moves the camera to frame the box like vtkRenderer::ResetCamera: the focal point
    // goes to the box centre and the position back along the unchanged view direction
    // until the bounding sphere fits the view angle; view-up and view angle are kept, the
    // parallel scale becomes the sphere radius.
    void frameBounds(const glm::vec3& box_min, const glm::vec3& box_max);
};

}  // namespace facetray::scene
