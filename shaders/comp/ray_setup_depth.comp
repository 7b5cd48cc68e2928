#version 460
#extension GL_GOOGLE_include_directive : require
// Ray setup, first dispatch: the nearest entering t per pixel (atomicMin on the float
// bits, which order like the floats since t > 0). Bindings 0-3: see ray_setup.glsl.
//   binding 4  storage image  r32ui entry depth, cleared to 0xFFFFFFFF, atomically lowered

#define RAY_SETUP_PARAMETERS_BINDING 5
#include "ray_setup.glsl"

layout(set = 0, binding = 4, r32ui) uniform coherent uimage2D entryDepth;

bool pixelMayTake(ivec2 pixel, uint tLowerBits) {
    return imageLoad(entryDepth, pixel).r >= tLowerBits;  // t >= 0: bits order as values
}

void recordHit(ivec2 pixel, uint tBits, uint faceReference) {
    imageAtomicMin(entryDepth, pixel, tBits);
}
