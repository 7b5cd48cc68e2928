#version 460
#extension GL_GOOGLE_include_directive : require
// Ray setup, first dispatch: the nearest entering t per pixel (atomicMin on the float
// bits, which order like the floats since t > 0) and, for bricks whose rays are walked to
// their box, the last entering and the last leaving crossing before the box (atomicMax).
// ray_setup_resolve.comp then picks the pixel's entry. Bindings 0-4: see ray_setup.glsl.
//   binding 5  storage image  r32ui entry depth, cleared to 0xFFFFFFFF, atomically lowered
//   binding 6  storage image  r32ui last entering crossing before the box, cleared to 0, raised
//   binding 7  storage image  r32ui last leaving crossing before the box, cleared to 0, raised

#define RAY_SETUP_PARAMETERS_BINDING 8
#define RAY_SETUP_CROSSINGS_BEFORE_BOX
#include "ray_setup.glsl"

layout(set = 0, binding = 5, r32ui) uniform coherent uimage2D entryDepth;
layout(set = 0, binding = 6, r32ui) uniform coherent uimage2D enteredBeforeBox;
layout(set = 0, binding = 7, r32ui) uniform coherent uimage2D leftBeforeBox;

bool pixelMayTake(ivec2 pixel, uint tLowerBits) {
    return imageLoad(entryDepth, pixel).r >= tLowerBits;  // t >= 0: bits order as values
}

void recordHit(ivec2 pixel, uint tBits, uint faceReference) {
    imageAtomicMin(entryDepth, pixel, tBits);
}

void recordCrossingBeforeBox(ivec2 pixel, uint tBits, bool leaving) {
    if (leaving) imageAtomicMax(leftBeforeBox, pixel, tBits);
    else imageAtomicMax(enteredBeforeBox, pixel, tBits);
}
