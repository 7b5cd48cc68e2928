// Parameters of the structured-brick marching pass; mirrors engine/volume/march_params.h
// (every member a vec4, so std140/std430/C++ layouts agree). The including shader
// defines MARCH_FRAME_BINDING, TRANSFER_TABLE_BINDING and MARCH_BRICK_BINDING (descriptor
// set 0) first.
#ifndef FACETRAY_MARCH_PARAMS_GLSL
#define FACETRAY_MARCH_PARAMS_GLSL

#include "march_frame.glsl"

// Once per brick (64 bytes): vertex-centred voxels, voxel 0 at bounds_min, voxel
// resolution - 1 at bounds_max. A storage buffer, not push constants: lavapipe would compile
// the shader again at every dispatch and keep what it compiled (gpu/compute_pipeline.h).
layout(std430, set = 0, binding = MARCH_BRICK_BINDING) readonly buffer MarchBrick {
    vec4 bounds_min;   // xyz
    vec4 bounds_max;   // xyz
    vec4 voxel_scale;  // xyz: (resolution - 1) / (bounds_max - bounds_min)
    uvec4 resolution;  // xyz: voxels per axis; w: offset of voxel 0 in the voxel buffer
} brick;

#endif
