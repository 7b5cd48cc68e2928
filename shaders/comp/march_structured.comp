#version 460
#extension GL_GOOGLE_include_directive : require
// Structured-brick marching: every pixel's ray through one axis-aligned brick of
// vertex-centred voxels, composited into the accumulation image. Bricks are dispatched
// one after another in front-to-back order. The specification is the C++ reference in
// engine/volume/reference_marcher.{h,cpp}; this shader performs the same operations.
//
// Descriptor set 0 (mirrored in engine/volume/march_params.h):
//   binding 0  storage buffer  MarchFrame (160 bytes)
//   binding 1  uniform texel buffer  r32f voxels, x fastest, the brick's from resolution.w
//   binding 2  uniform texel buffer  rgba32f transfer_table
//   binding 3  storage image   rgba32f accumulation, read and written
//   binding 4  storage buffer  uint occupancy[]: macro-cell header and flags (engine/volume/empty_space.h)
//   binding 5  storage buffer  MarchBrick (std430, 64 bytes): the dispatch's parameters
// Local size 8x8x1; dispatch ceil(width / 8) x ceil(height / 8) x 1.
//
// Samples lie at t = k * step along the unit-direction ray, for t in [t_enter, t_exit)
// of the brick box, so adjacent bricks continue one sample sequence.

#define MARCH_FRAME_BINDING 0
#define MARCH_BRICK_BINDING 5
#define VOXEL_BINDING 1
#define TRANSFER_TABLE_BINDING 2
#define ACCUMULATION_BINDING 3
#include "march_params.glsl"
#include "optical_model.glsl"
#include "ray_box.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

// A texel buffer, not a storage buffer: each lane reads its own voxels, which llvmpipe fetches
// with one gather where a storage-buffer load is a loop over the lanes.
layout(set = 0, binding = VOXEL_BINDING) uniform samplerBuffer voxelTexels;
float voxel(uint i) { return texelFetch(voxelTexels, int(i)).r; }

layout(set = 0, binding = ACCUMULATION_BINDING, rgba32f) uniform image2D accumulation_image;

// Header: macro cells per axis, voxel cells per macro cell, world size of one voxel (float
// bits); then one flag per macro cell, 0 where every sample has zero opacity.
layout(std430, set = 0, binding = 4) readonly buffer Occupancy {
    uvec4 stored_macro_dims;
    uvec4 stored_voxel_size_bits;
    uint occupied[];
};
// The header, copied at the start of main (march_frame.glsl says why).
uvec4 macro_dims = uvec4(1u), voxel_size_bits = uvec4(0u);

const float FAR_AWAY = 3.0e38;
const float MAX_SAMPLES = 1.0e9;      // per ray and brick
const float MAX_SAMPLE_INDEX = 4.0e9;  // below 2^32

// The smallest k with k * step >= t.
float firstSampleIndex(float t, float step) {
    float k = ceil(t / step);
    if (k * step < t) k += 1.0;
    if (k > 0.0 && (k - 1.0) * step >= t) k -= 1.0;
    return k;
}

float lerpScalar(float a, float b, float f) { return a + (b - a) * f; }

float sampleBrick(vec3 p) {
    const uvec3 res = brick.resolution.xyz;
    const vec3 last = vec3(res - 1u);
    const vec3 g = clamp((p - brick.bounds_min.xyz) * brick.voxel_scale.xyz, vec3(0.0), last);
    const vec3 cell = min(floor(g), last - 1.0);
    const vec3 f = g - cell;
    const uint row = res.x, slice = res.x * res.y;
    const uint base = brick.resolution.w + uint(cell.x) + row * (uint(cell.y) + res.y * uint(cell.z));
    const float x00 = lerpScalar(voxel(base), voxel(base + 1u), f.x);
    const float x10 = lerpScalar(voxel(base + row), voxel(base + row + 1u), f.x);
    const float x01 = lerpScalar(voxel(base + slice), voxel(base + slice + 1u), f.x);
    const float x11 = lerpScalar(voxel(base + slice + row), voxel(base + slice + row + 1u), f.x);
    return lerpScalar(lerpScalar(x00, x10, f.y), lerpScalar(x01, x11, f.y), f.z);
}

// The voxel cell holding p, as sampleBrick chooses it.
uvec3 voxelCell(vec3 p) {
    const vec3 last = vec3(brick.resolution.xyz - 1u);
    const vec3 g = clamp((p - brick.bounds_min.xyz) * brick.voxel_scale.xyz, vec3(0.0), last);
    return uvec3(min(floor(g), last - 1.0));
}

// Where the ray leaves the macro cell `m` (world-space box from the header).
float macroCellExit(Ray ray, uvec3 m) {
    const vec3 voxel = uintBitsToFloat(voxel_size_bits.xyz);
    const vec3 lo = brick.bounds_min.xyz + vec3(m * macro_dims.w) * voxel;
    const vec3 hi = min(lo + vec3(macro_dims.w) * voxel, brick.bounds_max.xyz);
    float t = FAR_AWAY;
    for (int a = 0; a < 3; ++a) {
        if (ray.direction[a] > 0.0) t = min(t, (hi[a] - ray.origin[a]) / ray.direction[a]);
        if (ray.direction[a] < 0.0) t = min(t, (lo[a] - ray.origin[a]) / ray.direction[a]);
    }
    return t;
}

void main() {
    loadMarchParams();
    macro_dims = stored_macro_dims;
    voxel_size_bits = stored_voxel_size_bits;
    const uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x >= frame.mode_table_size.z || pixel.y >= frame.mode_table_size.w) return;

    const Ray ray = cameraRay(frame.camera, pixel);
    float t_enter, t_exit;
    if (!intersectBox(ray, brick.bounds_min.xyz, brick.bounds_max.xyz, t_enter, t_exit)) return;

    const ivec2 texel = ivec2(pixel);
    const vec4 accumulation = imageLoad(accumulation_image, texel);
    const float s_min = frame.window_and_step.x, inverse_width = frame.window_and_step.y;
    const float exponent = frame.window_and_step.z, step = frame.window_and_step.w;
    const float termination = frame.background_and_termination.w;
    const bool mip = COMPOSITING_MODE == MARCH_MODE_MAXIMUM_INTENSITY;

    float transmittance = 1.0 - accumulation.a;
    if (!mip && transmittance < termination) return;
    vec3 color = accumulation.rgb;
    float largest = accumulation.r;
    uint samples = 0u;
    // The budget bounds the loop even where float t stops resolving single steps.
    const uint budget = uint(min((t_exit - t_enter) / step, MAX_SAMPLES)) + 2u;
    uint k = uint(min(firstSampleIndex(t_enter, step), MAX_SAMPLE_INDEX));
    for (uint n = 0u; n < budget; ++n, ++k) {
        const float t = float(k) * step;
        if (!(t < t_exit)) break;
        const vec3 p = ray.origin + t * ray.direction;
        const uvec3 m = voxelCell(p) / macro_dims.w;
        if (occupied[m.x + macro_dims.x * (m.y + macro_dims.y * m.z)] == 0u) {
            // Every sample up to the macro cell's exit has alpha 0 and changes nothing: resume
            // at the last sample before the exit (a margin for rounding), at least one on.
            const float next = firstSampleIndex(macroCellExit(ray, m), step);
            k = max(k, uint(min(max(next - 2.0, 0.0), MAX_SAMPLE_INDEX)));  // the loop adds one
            continue;
        }
        const float s = windowScalar(sampleBrick(p), s_min, inverse_width);
        ++samples;
        if (mip) {
            largest = max(largest, s);
            continue;
        }
        const vec4 c = classifySample(s, FULL_INTEREST);
        const float alpha = correctOpacity(c.a, exponent);
        const float weight = transmittance * alpha;
        color += weight * c.rgb;
        transmittance *= 1.0 - alpha;
        if (transmittance < termination) break;
    }
    if (samples == 0u) return;
    imageStore(accumulation_image, texel,
               mip ? vec4(largest, 0.0, 0.0, 1.0) : vec4(color, 1.0 - transmittance));
}
