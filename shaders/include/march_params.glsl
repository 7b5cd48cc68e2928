// Parameters of the structured-brick marching pass; mirrors engine/volume/march_params.h
// (every member a vec4, so std140/std430/C++ layouts agree). The including shader
// defines MARCH_FRAME_BINDING, TRANSFER_TABLE_BINDING and MARCH_BRICK_BINDING (descriptor
// set 0) first.
#ifndef FACETRAY_MARCH_PARAMS_GLSL
#define FACETRAY_MARCH_PARAMS_GLSL

#include "dispatch_parameters.glsl"
#include "march_frame.glsl"

// Once per brick (64 bytes): vertex-centred voxels, voxel 0 at bounds_min, voxel
// resolution - 1 at bounds_max.
struct MarchBrick {
    vec4 bounds_min;   // xyz
    vec4 bounds_max;   // xyz
    vec4 voxel_scale;  // xyz: (resolution - 1) / (bounds_max - bounds_min)
    uvec4 resolution;  // xyz: voxels per axis; w: offset of voxel 0 in the voxel buffer
};
DISPATCH_PARAMETERS(MARCH_BRICK_BINDING) MarchBrickBuffer { MarchBrick values; } brickBuffer;
// loadMarchParams() at the start of main copies both (march_frame.glsl says why).
MarchBrick brick;
void loadMarchParams() {
    loadMarchFrame();
    brick = brickBuffer.values;
}

#endif
