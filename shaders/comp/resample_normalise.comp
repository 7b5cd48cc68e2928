#version 460
#extension GL_GOOGLE_include_directive : require
// Resample splatting, second dispatch: every voxel's (scalar, DOI) as its weighted sums over
// its weight, the scalar mapped back from [0, 1] to the brick's range; voxels no splat reached
// get (range start, 0), as resampleReference (engine/volume/resample_splat_reference.cpp).
//
// Descriptor set 0:
//   binding 0  storage buffer  uint sums[] (readonly; resample_splat.comp)
//   binding 1  storage buffer  vec2 voxels[] (written), x fastest
//   binding 2  storage buffer  ResamplePush (as resample_splat.comp)
// Local size 64; dispatch ceil(voxels / 64) groups.
#include "dispatch_parameters.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

layout(std430, set = 0, binding = 0) readonly buffer Sums { uint sums[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Voxels { vec2 voxels[]; };

DISPATCH_PARAMETERS(2) ResamplePush {
    vec4 bounds_min;
    vec4 spacing;
    uvec4 resolution;
    vec4 range;
} grid;

void main() {
    const uint voxel = gl_GlobalInvocationID.x;
    if (voxel >= grid.resolution.x * grid.resolution.y * grid.resolution.z) return;
    const float w = float(sums[3u * voxel]);
    if (w == 0.0) {
        voxels[voxel] = vec2(grid.range.x, 0.0);
        return;
    }
    voxels[voxel] = vec2(grid.range.x + grid.range.y * (float(sums[3u * voxel + 1u]) / w), float(sums[3u * voxel + 2u]) / w);
}
