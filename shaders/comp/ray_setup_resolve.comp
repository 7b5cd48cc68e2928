#version 460
#extension GL_GOOGLE_include_directive : require
// Ray setup, between the two dispatches of a brick whose rays are walked to its box: a
// pixel whose last crossing of the submesh boundary before the box enters it starts there
// (inside the submesh where it meets the box), the others at the nearest entering hit
// from the box on, which ray_setup_depth.comp left in entry depth (referenceRaySetup).
//   binding 0  storage image  r32ui entry depth (read, written)
//   binding 1  storage image  r32ui last entering crossing before the box (0: none)
//   binding 2  storage image  r32ui last leaving crossing before the box (0: none)
//   binding 3  storage buffer       the pixels set up: x0, y0, x1, y1 inclusive
// Local size 8x8; dispatch over the rectangle.
#include "dispatch_parameters.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0, r32ui) uniform uimage2D entryDepth;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D enteredBeforeBox;
layout(set = 0, binding = 2, r32ui) uniform readonly uimage2D leftBeforeBox;

DISPATCH_PARAMETERS(3) Params {
    ivec4 rect;
} params;

// kCrossingOrderTolerance of ray_setup_reference.cpp: a leaving crossing this little
// (relative) beyond an entering one counts as before it.
const float CROSSING_ORDER_TOLERANCE = 1e-5;

void main() {
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) + params.rect.xy;
    if (any(greaterThan(pixel, params.rect.zw))) return;
    const uint entered = imageLoad(enteredBeforeBox, pixel).r;
    if (entered == 0u) return;
    const uint left = imageLoad(leftBeforeBox, pixel).r;
    if (left == 0u || uintBitsToFloat(entered) >= uintBitsToFloat(left) * (1.0 - CROSSING_ORDER_TOLERANCE))
        imageStore(entryDepth, pixel, uvec4(entered));
}
