#version 460
#extension GL_GOOGLE_include_directive : require
// After a brick's last depth layer, the ray setup of one more: counts the rays it would
// start (startsLayer, layer_start.glsl: an entry at a finite t before the ray leaves the
// brick's box and its interval), so that the host can say how many
// pixels render.depth_layers cut short instead of leaving them silently incomplete.
//   binding 0  storage image   r32ui entry_face   (the probe layer's ray setup)
//   binding 1  storage image   r32ui entry_depth
//   binding 2  storage image   rg32f ray_interval (near, far)
//   binding 3  storage buffer  uint raysPastLastLayer[] (per brick), added to
// Local size 8x8; dispatch over the brick's rectangle.
#include "camera.glsl"
#include "dispatch_parameters.glsl"
#include "ray_box.glsl"
#include "layer_start.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D entry_face_image;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D entry_depth_image;
layout(set = 0, binding = 2, rg32f) uniform readonly image2D ray_interval_image;
layout(std430, set = 0, binding = 3) buffer RaysPastLastLayer { uint raysPastLastLayer[]; };

DISPATCH_PARAMETERS(4) Params {
    PackedCamera camera;
    vec4 box_min;  // xyz: the brick's box
    vec4 box_max;
    ivec4 rect;    // the pixels set up: x0, y0, x1, y1 inclusive
    uvec4 brick;   // x: the brick's index
} params;

const uint NO_FACE = 0xFFFFFFFFu;

void main() {
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) + params.rect.xy;
    if (any(greaterThan(pixel, params.rect.zw))) return;
    if (imageLoad(entry_face_image, pixel).r == NO_FACE) return;
    const float tEntry = uintBitsToFloat(imageLoad(entry_depth_image, pixel).r);
    float tb0, tb1;
    if (startsLayer(cameraRay(params.camera, uvec2(pixel)), params.box_min.xyz, params.box_max.xyz, tEntry,
                    imageLoad(ray_interval_image, pixel).xy, tb0, tb1))
        atomicAdd(raysPastLastLayer[params.brick.x], 1u);
}
