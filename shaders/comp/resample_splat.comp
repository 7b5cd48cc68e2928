#version 460
#extension GL_GOOGLE_include_directive : require
// Resample splatting, first dispatch (thesis §2.3.1.5): one invocation per cell splat adds
// its Gaussian weight, weight * scalar and weight * DOI to every voxel within its support, in
// fixed point (integer additions are associative, so the sums do not depend on thread
// timing). The specification is resampleReference in engine/volume/resample_splat_reference.cpp.
//
// Descriptor set 0:
//   binding 0  storage buffer  Splat splats[] (readonly; resample_splat_reference.h)
//   binding 1  storage buffer  uint sums[]: 3 per voxel, x fastest, cleared to 0
//   binding 2  storage buffer  ResamplePush (engine/volume/resample_splat_pass.h)
// Local size 64; dispatch ceil(splats / 64) groups.
#include "dispatch_parameters.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

struct Splat {
    vec4 centre_radius;
    vec4 value_doi_weight;
};

layout(std430, set = 0, binding = 0) readonly buffer Splats { Splat splats[]; };
layout(std430, set = 0, binding = 1) buffer Sums { uint sums[]; };

struct ResamplePush {
    vec4 bounds_min;   // xyz
    vec4 spacing;      // xyz: world distance between voxels; w: fixed-point scale
    uvec4 resolution;  // xyz: voxels per axis; w: splat count
    vec4 range;        // x: scalar of normalised 0, y: range width (normalise pass)
};
DISPATCH_PARAMETERS(2) ResamplePushBuffer { ResamplePush values; } gridBuffer;
ResamplePush grid;  // copied at the start of main (dispatch_parameters.glsl)

float splatWeight(float d2, float radius) {
    const float r2 = radius * radius;
    return d2 <= r2 ? exp(-2.0 * d2 / r2) : 0.0;
}

void main() {
    grid = gridBuffer.values;
    const uint index = gl_GlobalInvocationID.x;
    if (index >= grid.resolution.w) return;
    const Splat s = splats[index];
    const vec3 c = s.centre_radius.xyz;
    const float radius = s.centre_radius.w;
    const vec3 lo = grid.bounds_min.xyz, spacing = grid.spacing.xyz;
    const ivec3 res = ivec3(grid.resolution.xyz);
    const ivec3 first = max(ivec3(ceil((c - radius - lo) / spacing)), ivec3(0));
    const ivec3 last = min(ivec3(floor((c + radius - lo) / spacing)), res - 1);
    const float scale = grid.spacing.w;
    for (int z = first.z; z <= last.z; ++z)
        for (int y = first.y; y <= last.y; ++y)
            for (int x = first.x; x <= last.x; ++x) {
                const vec3 d = lo + vec3(x, y, z) * spacing - c;
                const float w = splatWeight(dot(d, d), radius) * s.value_doi_weight.z;
                if (!(w > 0.0)) continue;
                const uint voxel = 3u * uint(x + res.x * (y + res.y * z));
                atomicAdd(sums[voxel], uint(round(w * scale)));
                atomicAdd(sums[voxel + 1u], uint(round(w * s.value_doi_weight.x * scale)));
                atomicAdd(sums[voxel + 2u], uint(round(w * s.value_doi_weight.y * scale)));
            }
}
