#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// Line rasterization into the orientation tensor (thesis §3.4.3.1), one invocation per
// weighted segment, as accumulateTensorsFixed in engine/lines/tensor_accumulation.cpp:
// integer fixed-point atomics, so the sums do not depend on the order of the invocations.
//   binding 0  storage buffer  WeightedSegment segments[] (pixel coordinates)
//   binding 1  storage buffer  int sums[10 per pixel]: context (xx, xy, yy, L), focus (the same
//                              weighted by doi_s), count·doi_c, count·doi_d; with a stride of 18 the
//                              direction fields count·v, count·doi_c·v, count·doi_d·v, count·doi_s·v
#include "lines_raster.glsl"

layout(local_size_x = 16) in;  // small groups balance lines of unequal length over the threads

layout(std430, binding = 0) readonly buffer Segments { WeightedSegment segments[]; };
layout(std430, binding = 1) buffer Sums { int sums[]; };

struct Params {
    uint width;
    uint height;
    uint segmentCount;
    uint stride;  // ints per pixel: 10, or 18 with the direction fields
};
DISPATCH_PARAMETERS(2) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

// Adds the segment's share at `pixel`, t along it (the visit of accumulateTensorsFixed).
void add(ivec2 pixel, float t, float share, WeightedSegment s, vec4 tensor, vec2 v) {
    const uint base = params.stride * (uint(pixel.y) * params.width + uint(pixel.x));
    const float weight = s.start.x * share;
    atomicAdd(sums[base + 0], linesFixedPoint(weight * tensor.x));
    atomicAdd(sums[base + 1], linesFixedPoint(weight * tensor.y));
    atomicAdd(sums[base + 2], linesFixedPoint(weight * tensor.z));
    atomicAdd(sums[base + 3], linesFixedPoint(weight * tensor.w));
    const vec3 doi = weight * (s.start.yzw + t * (s.end.xyz - s.start.yzw));  // (doi_c, doi_d, doi_s) along the line
    if (doi.z != 0.0) {
        atomicAdd(sums[base + 4], linesFixedPoint(doi.z * tensor.x));
        atomicAdd(sums[base + 5], linesFixedPoint(doi.z * tensor.y));
        atomicAdd(sums[base + 6], linesFixedPoint(doi.z * tensor.z));
        atomicAdd(sums[base + 7], linesFixedPoint(doi.z * tensor.w));
    }
    if (doi.x != 0.0) atomicAdd(sums[base + 8], linesFixedPoint(doi.x));
    if (doi.y != 0.0) atomicAdd(sums[base + 9], linesFixedPoint(doi.y));
    if (params.stride == LINES_SUMS_PER_PIXEL) return;
    const float levels[4] = float[4](weight, doi.x, doi.y, doi.z);
    for (uint k = 0u; k < 4u; ++k) {
        atomicAdd(sums[base + 10u + 2u * k], linesFixedPoint(levels[k] * v.x));
        atomicAdd(sums[base + 11u + 2u * k], linesFixedPoint(levels[k] * v.y));
    }
}

void main() {
    params = paramsBuffer.values;
    const uint index = gl_GlobalInvocationID.x;
    if (index >= params.segmentCount) return;
    const WeightedSegment s = segments[index];
    const vec2 p0 = s.ends.xy, p1 = s.ends.zw;
    const vec2 d = p1 - p0;
    const float len = sqrt(d.x * d.x + d.y * d.y);
    if (len < 1e-6) return;
    const vec2 v = d / len;
    const vec4 tensor = vec4(v.x * v.x, v.x * v.y, v.y * v.y, 1.0);
    const bool alongX = abs(d.x) >= abs(d.y);
    const float major0 = alongX ? p0.x : p0.y, major1 = alongX ? p1.x : p1.y;
    const float minor0 = alongX ? p0.y : p0.x;
    const float dMajor = alongX ? d.x : d.y, dMinor = alongX ? d.y : d.x;
    const int majorSize = int(alongX ? params.width : params.height), minorSize = int(alongX ? params.height : params.width);
    if (abs(dMajor) < 1e-6) return;
    const int first = max(0, int(ceil(min(major0, major1) - 0.5)));
    const int last = min(majorSize - 1, int(ceil(max(major0, major1) - 0.5)) - 1);
    const float inverse = 1.0 / dMajor;
    const float spread = s.end.w;
    const bool parallelogram = alongX && spread >= 0.5;
    for (int m = first; m <= last; ++m) {
        const float t = (float(m) + 0.5 - major0) * inverse;
        const float minor = minor0 + t * dMinor;
        if (parallelogram) {
            const float lo = minor - spread, hi = minor + spread, inverseWidth = 0.5 / spread;
            const int n0 = max(0, int(floor(lo))), n1 = min(minorSize - 1, int(floor(hi)));
            for (int n = n0; n <= n1; ++n) {
                const float share = (min(hi, float(n + 1)) - max(lo, float(n))) * inverseWidth;
                if (share > 0.0) add(ivec2(m, n), t, share, s, tensor, v);
            }
            continue;
        }
        const int n = int(floor(minor));
        if (n < 0 || n >= minorSize) continue;
        add(alongX ? ivec2(m, n) : ivec2(n, m), t, 1.0, s, tensor, v);
    }
}
