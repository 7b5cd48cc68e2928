#include "scene/camera.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

namespace facetray::scene {

Ray packedCameraRay(const PackedCamera& camera, uint32_t px, uint32_t py) {
    const float fx = static_cast<float>(px) + 0.5f;
    const float fy = static_cast<float>(py) + 0.5f;
    const glm::vec3 plane = glm::vec3(camera.corner) + fx * glm::vec3(camera.pixel_dx) +
                            fy * glm::vec3(camera.pixel_dy);
    if (camera.eye.w != 0.0f) return Ray{glm::vec3(camera.eye) + plane, glm::vec3(camera.forward)};
    return Ray{glm::vec3(camera.eye), glm::normalize(plane)};
}

glm::vec3 Camera::forward() const { return glm::normalize(focal_point - position); }

glm::vec3 Camera::right() const { return glm::normalize(glm::cross(forward(), view_up)); }

glm::vec3 Camera::up() const { return glm::cross(right(), forward()); }

void Camera::validate() const {
    const glm::vec3 direction = focal_point - position;
    if (!(glm::length(direction) > 0.0f))
        throw std::invalid_argument("camera position and focal point coincide");
    if (!(glm::length(glm::cross(glm::normalize(direction), view_up)) > 1e-6f))
        throw std::invalid_argument("camera view-up is zero or parallel to the view direction");
    if (projection == Projection::Perspective && !(view_angle_deg > 0.0f && view_angle_deg < 180.0f))
        throw std::invalid_argument("camera view angle " + std::to_string(view_angle_deg) +
                                    " is not between 0 and 180 degrees");
    if (projection == Projection::Orthographic && !(parallel_scale > 0.0f))
        throw std::invalid_argument("camera parallel scale " + std::to_string(parallel_scale) +
                                    " is not positive");
}

glm::mat4 Camera::viewMatrix() const { return glm::lookAt(position, focal_point, up()); }

glm::mat4 Camera::projectionMatrix(float aspect, float near_plane, float far_plane) const {
    glm::mat4 clip;
    if (projection == Projection::Perspective) {
        clip = glm::perspectiveRH_ZO(glm::radians(view_angle_deg), aspect, near_plane, far_plane);
    } else {
        const float half_width = parallel_scale * aspect;
        clip = glm::orthoRH_ZO(-half_width, half_width, -parallel_scale, parallel_scale, near_plane,
                               far_plane);
    }
    clip[1][1] = -clip[1][1];  // Vulkan's NDC y points down; row 0 shows the camera's up
    return clip;
}

PackedCamera Camera::packed(uint32_t width, uint32_t height) const {
    const bool ortho = projection == Projection::Orthographic;
    // Half the view height at distance 1 (perspective) or in world units (orthographic).
    const float half_height =
        ortho ? parallel_scale : std::tan(glm::radians(view_angle_deg) * 0.5f);
    const float half_width = half_height * static_cast<float>(width) / static_cast<float>(height);
    const float pixel_size = 2.0f * half_height / static_cast<float>(height);  // square pixels
    const glm::vec3 f = forward(), r = right(), u = up();
    const glm::vec3 corner = (ortho ? glm::vec3(0.0f) : f) - half_width * r + half_height * u;
    return PackedCamera{glm::vec4(position, ortho ? 1.0f : 0.0f), glm::vec4(f, 0.0f),
                        glm::vec4(corner, 0.0f), glm::vec4(pixel_size * r, 0.0f),
                        glm::vec4(-pixel_size * u, 0.0f)};
}

Ray Camera::rayForPixel(uint32_t px, uint32_t py, uint32_t width, uint32_t height) const {
    return packedCameraRay(packed(width, height), px, py);
}

void Camera::frameBounds(const glm::vec3& box_min, const glm::vec3& box_max) {
    const glm::vec3 direction = forward();
    const glm::vec3 center = 0.5f * (box_min + box_max);
    float radius = 0.5f * glm::length(box_max - box_min);
    if (!(radius > 0.0f)) radius = 0.5f;  // a point: vtkRenderer falls back to a unit box too
    const float distance = radius / std::sin(glm::radians(view_angle_deg) * 0.5f);
    view_up = up();
    focal_point = center;
    position = center - distance * direction;
    parallel_scale = radius;
}

}  // namespace facetray::scene
