#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// The binned time series of thesis §3.3.2.2, post-processing: shading, four-level colour and
// LIC combined by eq. 3.3, per pixel as binnedSeriesImage in engine/lines/binned_time_series.cpp
// (read the rules there).
//   binding 0  storage image   rgba32f DOI sums (Σc·doi_c, Σc·doi_d, Σc·doi_s, C)
//   binding 1  storage buffer  int sums[stride per pixel]: the direction fields at 10..17 (D, D_c, D_d, D_s)
//   binding 2  storage buffer  uint maxCount (fixed point)
//   binding 3  storage image   rgba32f output colour
#include "four_level.glsl"
#include "lines_noise.glsl"
#include "lines_raster.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D doi_image;
layout(std430, binding = 1) readonly buffer Sums { int sums[]; };
layout(std430, binding = 2) readonly buffer MaxCount { uint maxCount; };
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D output_image;

struct Params {
    ivec2 size;
    uint transfer;  // 0 linear, otherwise log
    uint stride;    // ints per pixel in sums
    vec4 background;
    vec4 tone;      // scale, offset, gamma, relief
    vec4 weights;   // w_s, w_c, w_l, 0
    uvec4 lic;      // steps, low-frequency cell, seed, 0
    vec4 criterionColour, featureColour, setColour;
};
DISPATCH_PARAMETERS(4) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

const uint HIGH_FREQUENCY_LEVEL = 100u, LOW_FREQUENCY_LEVEL = 101u;

float density(float C) {
    const float maxC = float(maxCount) / LINES_FIXED_POINT_SCALE;
    if (!(C > 0.0) || !(maxC > 0.0)) return 0.0;
    return params.transfer == 0u ? min(1.0, C / maxC) : min(1.0, log(1.0 + C) / log(1.0 + maxC));
}

// C' in x, (DOI'_c, DOI'_d, DOI'_s) in yzw, at a pixel clamped into the image.
vec4 transformed(ivec2 p) {
    p = clamp(p, ivec2(0), params.size - 1);
    const vec4 s = imageLoad(doi_image, p);
    const float C = s.w;
    const float d = clamp(density(C) * params.tone.x + params.tone.y, 0.0, 1.0);
    if (!(C > 0.0)) return vec4(d, 0.0, 0.0, 0.0);
    return vec4(d, pow(clamp(s.x / C, 0.0, 1.0), params.tone.z), pow(clamp(s.y / C, 0.0, 1.0), params.tone.z),
                pow(clamp(s.z / C, 0.0, 1.0), params.tone.z));
}

vec2 unitOrZero(vec2 v) {
    const float length = sqrt(v.x * v.x + v.y * v.y);
    return length > 1e-6 ? v / length : vec2(0.0);
}

vec2 direction(ivec2 p) {
    const uint base = params.stride * (uint(p.y) * uint(params.size.x) + uint(p.x)) + 10u;
    vec2 d[4];
    for (uint k = 0u; k < 4u; ++k)
        d[k] = vec2(sums[base + 2u * k], sums[base + 2u * k + 1u]) * (1.0 / LINES_FIXED_POINT_SCALE);
    const vec3 doi = transformed(p).yzw;
    vec2 v = unitOrZero(d[0]);
    v = mix(v, unitOrZero(d[1]), clamp(doi.x - doi.z, 0.0, 1.0));
    v = mix(v, unitOrZero(d[3]), clamp(doi.z - doi.y, 0.0, 1.0));
    v = mix(v, unitOrZero(d[2]), clamp(doi.y, 0.0, 1.0));
    return unitOrZero(v);
}

// Eq. 3.2: the fine noise where lambda is 1, the coarse noise where it is 0.
float noise(uvec2 c, float lambda) {
    return linesNoiseValue(c.x, c.y, HIGH_FREQUENCY_LEVEL, params.lic.z) * lambda +
           linesNoiseValue(c.x / params.lic.y, c.y / params.lic.y, LOW_FREQUENCY_LEVEL, params.lic.z) * (1.0 - lambda);
}

float height(ivec2 p, int k) {
    const vec4 t = transformed(p);
    return k == 0 ? t.x : k == 1 ? t.w : k == 2 ? t.z : t.y;
}

void main() {
    params = paramsBuffer.values;
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= params.size.x || p.y >= params.size.y) return;
    if (!(imageLoad(doi_image, p).w > 0.0)) {
        imageStore(output_image, p, vec4(params.background.rgb, 1.0));
        return;
    }
    const vec3 light = normalize(vec3(-1.0, 1.0, 2.0));
    float shading = 1.0;
    for (int k = 0; k < 4; ++k) {
        const float gx = (height(p + ivec2(1, 0), k) - height(p - ivec2(1, 0), k)) * 0.5 * params.tone.w;
        const float gy = (height(p + ivec2(0, 1), k) - height(p - ivec2(0, 1), k)) * 0.5 * params.tone.w;
        const vec3 normal = normalize(vec3(-gx, gy, 1.0));
        shading = min(shading, clamp(dot(normal, light) / light.z, 0.0, 1.0));
    }
    const vec4 t = transformed(p);
    const vec3 colour = fourLevelColour(vec3(1.0), t.yzw, params.criterionColour.rgb, params.featureColour.rgb, params.setColour.rgb, 1.0) * t.x;
    const float lambda = max(t.w, t.z);
    float sum = noise(uvec2(p), lambda);
    int samples = 1;
    for (int way = 1; way >= -1; way -= 2) {
        vec2 q = vec2(p) + 0.5;
        for (uint j = 0u; j < params.lic.x; ++j) {
            const vec2 v = direction(ivec2(q));
            if (v == vec2(0.0)) break;
            q += float(way) * v;
            if (!(q.x >= 0.0 && q.y >= 0.0 && q.x < float(params.size.x) && q.y < float(params.size.y))) break;
            sum += noise(uvec2(ivec2(q)), lambda);
            ++samples;
        }
    }
    const float licValue = clamp(0.5 + (sum / float(samples) - 0.5) * sqrt(float(samples)) * 0.5, 0.0, 1.0);
    const float luminance = (shading * params.weights.x + 1.0 - params.weights.x) * (licValue * params.weights.z + 1.0 - params.weights.z);
    imageStore(output_image, p, vec4((colour * params.weights.y + vec3(1.0 - params.weights.y)) * luminance, 1.0));
}
