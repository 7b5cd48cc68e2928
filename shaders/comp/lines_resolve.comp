#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// Fixed-point tensor sums to float images (tensorImagesFromFixed), and the largest L for the
// density transfer: reduced in the workgroup first, so that one invocation per group (not per
// pixel, nor per line in the accumulation) touches the contended global maximum.
//   binding 0  storage buffer  int sums[stride per pixel] (the first ten resolved)
//   binding 1  storage image   rgba32f context tensor (Σvx², Σvx·vy, Σvy², L)
//   binding 2  storage image   rgba32f focus tensor
//   binding 3  storage buffer  uint maxCount (fixed point; zero before the pass)
//   binding 4  storage image   rgba32f DOI sums (Σc·doi_c, Σc·doi_d, Σc·doi_s, L)
#include "lines_raster.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(std430, binding = 0) readonly buffer Sums { int sums[]; };
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D context_image;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D focus_image;
layout(std430, binding = 3) buffer MaxCount { uint maxCount; };
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D doi_image;

shared uint groupMax;

DISPATCH_PARAMETERS(5) Params {
    uint width;
    uint height;
    uint stride;
};

void main() {
    if (gl_LocalInvocationIndex == 0u) groupMax = 0u;
    barrier();
    const uvec2 p = gl_GlobalInvocationID.xy;
    const bool inside = p.x < width && p.y < height;
    if (inside) atomicMax(groupMax, uint(max(sums[stride * (p.y * width + p.x) + 3u], 0)));
    barrier();
    if (gl_LocalInvocationIndex == 0u) atomicMax(maxCount, groupMax);
    if (!inside) return;
    const uint base = stride * (p.y * width + p.x);
    const float unit = 1.0 / LINES_FIXED_POINT_SCALE;
    imageStore(context_image, ivec2(p), vec4(sums[base], sums[base + 1], sums[base + 2], sums[base + 3]) * unit);
    imageStore(focus_image, ivec2(p), vec4(sums[base + 4], sums[base + 5], sums[base + 6], sums[base + 7]) * unit);
    imageStore(doi_image, ivec2(p), vec4(sums[base + 8], sums[base + 9], sums[base + 7], sums[base + 3]) * unit);
}
