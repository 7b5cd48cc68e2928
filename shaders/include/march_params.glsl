// Parameters of the structured-brick marching pass; mirrors engine/volume/march_params.h
// (every member a vec4, so std140/std430/C++ layouts agree). The including shader
// defines MARCH_FRAME_BINDING (descriptor set 0) before including this file, and
// TRANSFER_TABLE_BINDING for finishPixel.
#ifndef FACETRAY_MARCH_PARAMS_GLSL
#define FACETRAY_MARCH_PARAMS_GLSL

#include "camera.glsl"
#include "transfer_function.glsl"

#ifndef MARCH_FRAME_BINDING
#error "define MARCH_FRAME_BINDING before including march_params.glsl"
#endif

const uint MARCH_MODE_EMISSION_ABSORPTION = 0u;
const uint MARCH_MODE_MAXIMUM_INTENSITY = 1u;

// Once per frame (uniform buffer, 128 bytes).
layout(std140, set = 0, binding = MARCH_FRAME_BINDING) uniform MarchFrame {
    PackedCamera camera;
    vec4 window_and_step;             // s_min, 1 / (s_max - s_min), step / unit_distance, step
    vec4 background_and_termination;  // background rgb, termination transmittance
    uvec4 mode_table_size;            // mode, transfer table entries, image width, height
} frame;

// Once per brick (push constants, 64 bytes): vertex-centred voxels, voxel 0 at
// bounds_min, voxel resolution - 1 at bounds_max.
layout(push_constant, std430) uniform MarchBrick {
    vec4 bounds_min;   // xyz
    vec4 bounds_max;   // xyz
    vec4 voxel_scale;  // xyz: (resolution - 1) / (bounds_max - bounds_min)
    uvec4 resolution;  // xyz: voxels per axis; w: offset of voxel 0 in the voxel buffer
} brick;

// Output colour over the background from an accumulation pixel (see
// engine/volume/reference_marcher.h, finishPixel).
vec4 finishPixel(vec4 accumulation) {
    const vec3 background = frame.background_and_termination.xyz;
    if (frame.mode_table_size.x == MARCH_MODE_EMISSION_ABSORPTION)
        return vec4(accumulation.rgb + (1.0 - accumulation.a) * background, accumulation.a);
    if (accumulation.a == 0.0) return vec4(background, 0.0);
    const vec4 c = lookupTransferTable(accumulation.r, frame.mode_table_size.y);
    return vec4(c.a * c.rgb + (1.0 - c.a) * background, c.a);
}

#endif
