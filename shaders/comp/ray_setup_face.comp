#version 460
#extension GL_GOOGLE_include_directive : require
// Ray setup, second dispatch: the same hits again; among those at the pixel's nearest t
// the smallest face reference wins, so ties (shared edges) resolve deterministically.
// Bindings 0-4: see ray_setup.glsl.
//   binding 5  storage image  r32ui entry depth, as ray_setup_depth.comp left it (read only)
//   binding 6  storage image  r32ui entry face, cleared to 0xFFFFFFFF, atomically lowered

#define RAY_SETUP_PARAMETERS_BINDING 7
#include "ray_setup.glsl"

layout(set = 0, binding = 5, r32ui) uniform readonly uimage2D entryDepth;
layout(set = 0, binding = 6, r32ui) uniform coherent uimage2D entryFace;

bool pixelMayTake(ivec2 pixel, uint tLowerBits) {
    const uint nearest = imageLoad(entryDepth, pixel).r;
    return nearest != 0xFFFFFFFFu && nearest >= tLowerBits;
}

void recordHit(ivec2 pixel, uint tBits, uint faceReference) {
    if (imageLoad(entryDepth, pixel).r == tBits) imageAtomicMin(entryFace, pixel, faceReference);
}
