#version 460
#extension GL_GOOGLE_include_directive : require
// One depth layer of one resampled (structured) or empty brick of a hybrid mesh rendering
// (thesis §2.3.1.5): every pixel's ray marches its brick's voxels only inside the mesh, from
// where the ray enters the brick's boundary shell (entry images) to where it leaves it (exit
// images), clipped to the brick box, and composites into the shared accumulation image. Samples
// follow the unstructured traversal's rule (compositeSegment of unstructured_traverse.comp):
// ceil(length / step) samples at the midpoints of equal parts, so the optical depth of a segment
// does not depend on the brick type and brick transitions do not show. Mesh boundary faces are
// drawn where the ray enters and leaves the mesh inside the box. Each ray is limited to its
// interval (near, far) before the next surface layer, as in the unstructured traversal.
// Samples in macro cells whose samples all have alpha 0 (engine/volume/empty_space.h) are
// jumped over, which leaves the image as it is. The specification is
// renderResampledBrickReference in engine/volume/resampled_march_reference.cpp.
//
// Descriptor set 0 (mirrored in engine/volume/resampled_march_pass.h):
//   binding 0   storage buffer  MarchFrame (160 bytes)
//   binding 1   storage buffer  vec2 voxels[] (scalar, DOI), x fastest (unused for empty bricks)
//   binding 2   uniform texel buffer  rgba32f transfer_table
//   binding 3   storage buffer  uint words[]      the entry shell (exit faces share its addresses)
//   binding 4   storage buffer  vec4 vertices[]   the shell's vertices (device_vertices.h, w 0)
//   binding 5   storage image   r32ui entry_face  ray setup on the entry shell
//   binding 6   storage image   r32ui entry_depth
//   binding 7   storage image   r32ui exit_face   ray setup on the exit shell, from entry_depth
//   binding 8   storage image   r32ui exit_depth
//   binding 9   storage image   rgba32f accumulation (read and written)
//   binding 10  storage image   r32ui next_start  where the next layer starts (written in the rect)
//   binding 11  storage image   rg32f ray_interval (near, far): samples only there
//   binding 12  storage buffer  uint occupancy[]  macro-cell header and flags (read where resolution.w is 1)
//   binding 13  storage buffer  ResampledBrickParams (std430, 80 bytes); frame and parameters in
//                               storage buffers so that lavapipe does not recompile the shader
//                               for every dispatch (gpu/compute_pipeline.h)
// Local size 8x8x1; dispatch over pixel_rect.

#define MARCH_FRAME_BINDING 0
#define TRANSFER_TABLE_BINDING 2
#include "dispatch_parameters.glsl"
#include "march_frame.glsl"
#include "optical_model.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(std430, set = 0, binding = 1) readonly buffer Voxels { vec2 voxels[]; };
layout(std430, set = 0, binding = 3) readonly buffer Words { uint words[]; };
layout(std430, set = 0, binding = 4) readonly buffer Vertices { vec4 vertices[]; };
layout(set = 0, binding = 5, r32ui) uniform readonly uimage2D entry_face_image;
layout(set = 0, binding = 6, r32ui) uniform readonly uimage2D entry_depth_image;
layout(set = 0, binding = 7, r32ui) uniform readonly uimage2D exit_face_image;
layout(set = 0, binding = 8, r32ui) uniform readonly uimage2D exit_depth_image;
layout(set = 0, binding = 9, rgba32f) uniform image2D accumulation_image;
layout(set = 0, binding = 10, r32ui) uniform writeonly uimage2D next_start_image;
layout(set = 0, binding = 11, rg32f) uniform readonly image2D ray_interval_image;
// Header: macro cells per axis, voxel cells per macro cell, world size of one voxel (float
// bits); then one flag per macro cell, 0 where every sample has zero opacity.
layout(std430, set = 0, binding = 12) readonly buffer Occupancy {
    uvec4 stored_macro_dims;
    uvec4 stored_voxel_size_bits;
    uint occupied[];
};
// The header, copied at the start of main (march_frame.glsl says why).
uvec4 macro_dims = uvec4(1u), voxel_size_bits = uvec4(0u);

struct ResampledBrickParams {
    vec4 bounds_min;   // xyz: brick box; w: 1 with voxels, 0 for an empty brick (boundary only)
    vec4 bounds_max;   // xyz: brick box; w: 1 to tint the samples (the resampled-brick view)
    vec4 voxel_scale;  // xyz: (resolution - 1) / (bounds_max - bounds_min)
    uvec4 resolution;  // xyz: voxels per axis; w: 1 to skip the empty macro cells of binding 12
    ivec4 pixel_rect;  // x0, y0, x1, y1 inclusive
};
DISPATCH_PARAMETERS(13) ResampledBrickParamsBuffer { ResampledBrickParams values; } brickBuffer;
ResampledBrickParams brick;  // copied at the start of main

#include "tsfsl.glsl"
#include "ray_box.glsl"

const uint NO_FACE = 0xFFFFFFFFu;
const uint NO_FURTHER_LAYER = 0xFFFFFFFFu;
const float FAR_AWAY = 3.0e38;
const float MAX_SUB_STEPS = 1048576.0;
const vec3 TINT = vec3(1.0, 0.0, 0.0);
const uint SHELL_GAP_ULPS = 16u;  // kShellGapUlps: the next entry may lie this close before the exit

vec2 sampleVoxels(vec3 p) {
    const uvec3 res = brick.resolution.xyz;
    const vec3 last = vec3(res - 1u);
    const vec3 g = clamp((p - brick.bounds_min.xyz) * brick.voxel_scale.xyz, vec3(0.0), last);
    const vec3 cell = min(floor(g), last - 1.0);
    const vec3 f = g - cell;
    const uint row = res.x, slice = res.x * res.y;
    const uint base = uint(cell.x) + row * (uint(cell.y) + res.y * uint(cell.z));
    const vec2 x00 = mix(voxels[base], voxels[base + 1u], f.x);
    const vec2 x10 = mix(voxels[base + row], voxels[base + row + 1u], f.x);
    const vec2 x01 = mix(voxels[base + slice], voxels[base + slice + 1u], f.x);
    const vec2 x11 = mix(voxels[base + slice + row], voxels[base + slice + row + 1u], f.x);
    return mix(mix(x00, x10, f.y), mix(x01, x11, f.y), f.z);
}

// The macro cell of the voxel cell sampleVoxels reads at p.
uvec3 macroCellOf(vec3 p) {
    const vec3 last = vec3(brick.resolution.xyz - 1u);
    const vec3 g = clamp((p - brick.bounds_min.xyz) * brick.voxel_scale.xyz, vec3(0.0), last);
    return uvec3(min(floor(g), last - 1.0)) / macro_dims.w;
}

// Where the ray leaves macro cell m (its world box from the header).
float macroCellExit(Ray ray, uvec3 m) {
    const vec3 voxel = uintBitsToFloat(voxel_size_bits.xyz);
    const vec3 lo = brick.bounds_min.xyz + vec3(m * macro_dims.w) * voxel;
    const vec3 hi = min(lo + float(macro_dims.w) * voxel, brick.bounds_max.xyz);
    float t = FAR_AWAY;
    for (int a = 0; a < 3; ++a) {
        if (ray.direction[a] > 0.0) t = min(t, (hi[a] - ray.origin[a]) / ray.direction[a]);
        if (ray.direction[a] < 0.0) t = min(t, (lo[a] - ray.origin[a]) / ray.direction[a]);
    }
    return t;
}

// The area normal of a shell face (its sign does not matter to the boundary models).
vec3 faceNormal(uint reference) {
    const uint address = reference & TSFSL_LINK_MASK;
    const uint header = words[address];
    vec3 n = vec3(0.0);
    for (uint i = 0u; i < faceTriangleCount(header); ++i) {
        const uvec3 tri = faceTriangle(address, header, i);
        const vec3 p0 = vertexPosition(tri.x);
        n += cross(vertexPosition(tri.y) - p0, vertexPosition(tri.z) - p0);
    }
    return n;
}

void compositeBoundary(inout vec3 color, inout float transmittance, Ray ray, uint reference, bool frontFace) {
    const vec4 c = boundarySample(faceNormal(reference), ray.direction, frontFace);
    color += transmittance * c.a * c.rgb;
    transmittance *= 1.0 - c.a;
}

void main() {
    loadMarchFrame();
    brick = brickBuffer.values;
    if (brick.resolution.w != 0u) {  // binding 12 holds occupancy words only then
        macro_dims = stored_macro_dims;
        voxel_size_bits = stored_voxel_size_bits;
    }
    const uvec2 pixel = gl_GlobalInvocationID.xy + uvec2(brick.pixel_rect.xy);
    if (any(greaterThan(ivec2(pixel), brick.pixel_rect.zw))) return;
    const ivec2 texel = ivec2(pixel);
    imageStore(next_start_image, texel, uvec4(NO_FURTHER_LAYER));

    const uint entryFace = imageLoad(entry_face_image, texel).r;
    if (entryFace == NO_FACE) return;
    const float tEntry = uintBitsToFloat(imageLoad(entry_depth_image, texel).r);
    const uint exitFace = imageLoad(exit_face_image, texel).r;
    const float tExitShell = uintBitsToFloat(imageLoad(exit_depth_image, texel).r);
    if (isnan(tEntry) || isinf(tEntry)) return;
    const Ray ray = cameraRay(frame.camera, pixel);
    float tb0, tb1;
    if (!intersectBox(ray, brick.bounds_min.xyz, brick.bounds_max.xyz, tb0, tb1)) return;
    // Only the part of the ray before the next surface layer and behind the last one.
    const vec2 interval = imageLoad(ray_interval_image, texel).xy;
    tb0 = max(tb0, interval.x);
    tb1 = min(tb1, interval.y);
    if (tEntry >= tb1) return;
    // A closed shell always has an exit beyond an entry; without one the box ends the layer.
    const bool exitFound = exitFace != NO_FACE && !isnan(tExitShell) && !isinf(tExitShell);
    const float tExit = exitFound ? tExitShell : tb1;

    const vec4 accumulation = imageLoad(accumulation_image, texel);
    const bool mip = COMPOSITING_MODE == MARCH_MODE_MAXIMUM_INTENSITY;
    const float termination = frame.background_and_termination.w;
    vec3 color = accumulation.rgb;
    float transmittance = 1.0 - accumulation.a;
    float largest = accumulation.r;
    if (!mip && transmittance < termination) return;
    const bool boundary = drawsBoundary();
    bool sampled = false;

    if (boundary && (entryFace & TSFSL_ON_MESH_BOUNDARY_BIT) != 0u && tEntry >= tb0) {
        compositeBoundary(color, transmittance, ray, entryFace, true);
        sampled = true;
    }
    const float a = max(tEntry, tb0), b = min(tExit, tb1);
    if (brick.bounds_min.w != 0.0 && b > a && transmittance >= termination) {
        const float step = frame.window_and_step.w;
        const float n = min(max(1.0, ceil((b - a) / step)), MAX_SUB_STEPS);
        const float h = (b - a) / n;
        const float exponent = h * frame.window_and_step.z / step;
        const bool skipping = brick.resolution.w != 0u;
        for (float j = 0.0; j < n; j += 1.0) {
            const vec3 p = ray.origin + (a + (j + 0.5) * h) * ray.direction;
            const uvec3 m = skipping ? macroCellOf(p) : uvec3(0u);
            if (skipping && occupied[m.x + macro_dims.x * (m.y + macro_dims.y * m.z)] == 0u) {
                // Every sample up to the macro cell's exit has alpha 0 and changes nothing:
                // resume two samples before the exit (a margin for rounding), at least one on.
                j = max(j, floor((macroCellExit(ray, m) - a) / h - 0.5) - 2.0);  // the loop adds one
                continue;
            }
            const vec2 here = sampleVoxels(p);
            const float value = windowScalar(here.x, frame.window_and_step.x, frame.window_and_step.y);
            sampled = true;
            if (mip) {
                largest = max(largest, value);
                continue;
            }
            vec4 c = classifySample(value, here.y);
            if (brick.bounds_max.w != 0.0) c.rgb = 0.5 * (c.rgb + TINT);
            const float alpha = correctOpacity(c.a, exponent);
            color += transmittance * alpha * c.rgb;
            transmittance *= 1.0 - alpha;
            if (transmittance < termination) break;
        }
    }
    if (tExit < tb1 && transmittance >= termination) {
        if (boundary && exitFound && (exitFace & TSFSL_ON_MESH_BOUNDARY_BIT) != 0u && tExit >= tb0) {
            compositeBoundary(color, transmittance, ray, exitFace, false);
            sampled = true;
        }
        if (transmittance >= termination) {
            const uint bits = floatBitsToUint(tExit);
            imageStore(next_start_image, texel, uvec4(bits > SHELL_GAP_ULPS ? bits - SHELL_GAP_ULPS : 0u));
        }
    }
    if (sampled)
        imageStore(accumulation_image, texel, mip ? vec4(largest, 0.0, 0.0, 1.0) : vec4(color, 1.0 - transmittance));
}
