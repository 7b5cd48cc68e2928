// Ray generation from facetray::scene::PackedCamera (engine/scene/camera.h), with the
// same float operations in the same order as packedCameraRay() there.
#ifndef FACETRAY_CAMERA_GLSL
#define FACETRAY_CAMERA_GLSL

struct PackedCamera {
    vec4 eye;       // xyz: position; w: 0 perspective, 1 orthographic
    vec4 forward;   // xyz: unit view direction
    vec4 corner;    // xyz: top-left image corner (perspective: includes forward)
    vec4 pixel_dx;  // xyz: one pixel to the right
    vec4 pixel_dy;  // xyz: one pixel down (row 0 is the top of the image)
};

struct Ray {
    vec3 origin;
    vec3 direction;  // unit length
};

// The ray through the centre of pixel (px, py).
Ray cameraRay(PackedCamera camera, uvec2 pixel) {
    const float fx = float(pixel.x) + 0.5;
    const float fy = float(pixel.y) + 0.5;
    const vec3 plane = camera.corner.xyz + fx * camera.pixel_dx.xyz + fy * camera.pixel_dy.xyz;
    if (camera.eye.w != 0.0) return Ray(camera.eye.xyz + plane, camera.forward.xyz);
    return Ray(camera.eye.xyz, normalize(plane));
}

#endif
