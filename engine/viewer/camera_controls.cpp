#include "viewer/camera_controls.h"

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace facetray::viewer {

namespace {

glm::vec3 rotated(const glm::vec3& v, float angle, const glm::vec3& axis) {
    return glm::vec3(glm::rotate(glm::mat4(1.0f), angle, axis) * glm::vec4(v, 0.0f));
}

}  // namespace

void orbit(scene::Camera& camera, float dx, float dy, uint32_t height) {
    const float radiansPerPixel = glm::pi<float>() / float(height);
    glm::vec3 up = camera.up();
    glm::vec3 offset = rotated(camera.position - camera.focal_point, -dx * radiansPerPixel, up);
    const glm::vec3 right = glm::normalize(glm::cross(-offset, up));
    // Elevation as vtkCamera::Elevation: about the negated right vector, so a positive
    // angle raises the camera.
    offset = rotated(offset, dy * radiansPerPixel, -right);
    up = rotated(up, dy * radiansPerPixel, -right);
    camera.position = camera.focal_point + offset;
    camera.view_up = up;
}

void pan(scene::Camera& camera, float dx, float dy, uint32_t height) {
    // World units per pixel in the focal plane.
    const float halfHeight = camera.projection == scene::Projection::Orthographic
                                 ? camera.parallel_scale
                                 : glm::length(camera.position - camera.focal_point) *
                                       std::tan(glm::radians(camera.view_angle_deg) * 0.5f);
    const float unitsPerPixel = 2.0f * halfHeight / float(height);
    const glm::vec3 shift = (-dx * camera.right() + dy * camera.up()) * unitsPerPixel;
    camera.position += shift;
    camera.focal_point += shift;
}

void zoom(scene::Camera& camera, float factor) {
    if (camera.projection == scene::Projection::Orthographic) {
        camera.parallel_scale /= factor;
        return;
    }
    camera.position = camera.focal_point + (camera.position - camera.focal_point) / factor;
}

}  // namespace facetray::viewer
