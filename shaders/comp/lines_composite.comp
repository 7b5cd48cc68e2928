#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// Multi-scale compositing of the noise levels (eq. 3.12-3.14), as compositeNoise in
// engine/lines/noise_compositing.cpp: per pixel the anisotropy of every pyramid level and
// the diffused noise of the first n levels, read bilinearly at full resolution.
//   bindings 0-12   storage image  r32f anisotropy of levels 1..13 (unused ones repeat the last)
//   bindings 13-16  storage image  r32f noise of levels 1..4 (unused ones repeat the last)
//   binding 17      storage image  r32f S (written)
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D anisotropy0;
layout(set = 0, binding = 1, r32f) uniform readonly image2D anisotropy1;
layout(set = 0, binding = 2, r32f) uniform readonly image2D anisotropy2;
layout(set = 0, binding = 3, r32f) uniform readonly image2D anisotropy3;
layout(set = 0, binding = 4, r32f) uniform readonly image2D anisotropy4;
layout(set = 0, binding = 5, r32f) uniform readonly image2D anisotropy5;
layout(set = 0, binding = 6, r32f) uniform readonly image2D anisotropy6;
layout(set = 0, binding = 7, r32f) uniform readonly image2D anisotropy7;
layout(set = 0, binding = 8, r32f) uniform readonly image2D anisotropy8;
layout(set = 0, binding = 9, r32f) uniform readonly image2D anisotropy9;
layout(set = 0, binding = 10, r32f) uniform readonly image2D anisotropy10;
layout(set = 0, binding = 11, r32f) uniform readonly image2D anisotropy11;
layout(set = 0, binding = 12, r32f) uniform readonly image2D anisotropy12;
layout(set = 0, binding = 13, r32f) uniform readonly image2D noise0;
layout(set = 0, binding = 14, r32f) uniform readonly image2D noise1;
layout(set = 0, binding = 15, r32f) uniform readonly image2D noise2;
layout(set = 0, binding = 16, r32f) uniform readonly image2D noise3;
layout(set = 0, binding = 17, r32f) uniform writeonly image2D s_image;

struct Params {
    ivec2 size;  // level 1
    int levels;  // m
    int n;
    int d;
};
DISPATCH_PARAMETERS(18) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

const int MAX_LEVELS = 13;

ivec2 levelSize(int level) {
    ivec2 s = params.size;
    for (int i = 1; i < level; ++i) s = (s + 1) / 2;
    return s;
}

float loadAnisotropy(int level, ivec2 p) {
    switch (level) {
        case 1: return imageLoad(anisotropy0, p).r;
        case 2: return imageLoad(anisotropy1, p).r;
        case 3: return imageLoad(anisotropy2, p).r;
        case 4: return imageLoad(anisotropy3, p).r;
        case 5: return imageLoad(anisotropy4, p).r;
        case 6: return imageLoad(anisotropy5, p).r;
        case 7: return imageLoad(anisotropy6, p).r;
        case 8: return imageLoad(anisotropy7, p).r;
        case 9: return imageLoad(anisotropy8, p).r;
        case 10: return imageLoad(anisotropy9, p).r;
        case 11: return imageLoad(anisotropy10, p).r;
        case 12: return imageLoad(anisotropy11, p).r;
        case 13: return imageLoad(anisotropy12, p).r;
        default: return imageLoad(anisotropy12, p).r;
    }
}

float loadNoise(int level, ivec2 p) {
    switch (level) {
        case 1: return imageLoad(noise0, p).r;
        case 2: return imageLoad(noise1, p).r;
        case 3: return imageLoad(noise2, p).r;
        case 4: return imageLoad(noise3, p).r;
        default: return imageLoad(noise3, p).r;
    }
}

// One level read at full-resolution pixel p, bilinear, clamped (sampleLevel).
float sampleLevel(bool isNoise, int level, ivec2 p) {
    const ivec2 ls = levelSize(level);
    const vec2 s = (vec2(p) + 0.5) * vec2(ls) / vec2(params.size) - 0.5;
    const vec2 f = floor(s);
    const vec2 t = s - f;
    const ivec2 i = ivec2(f);
    float texel[4];
    for (int k = 0; k < 4; ++k) {
        const ivec2 q = clamp(i + ivec2(k & 1, k >> 1), ivec2(0), ls - 1);
        texel[k] = isNoise ? loadNoise(level, q) : loadAnisotropy(level, q);
    }
    const float top = texel[0] + t.x * (texel[1] - texel[0]);
    const float bottom = texel[2] + t.x * (texel[3] - texel[2]);
    return top + t.y * (bottom - top);
}

float A[MAX_LEVELS];

float at(int j) { return A[clamp(j, 1, params.levels) - 1]; }
float dropAt(int j) { return j >= 1 && j <= params.levels ? max(-(at(j + 1) - 2.0 * at(j) + at(j - 1)), 0.0) : 0.0; }

void main() {
    params = paramsBuffer.values;
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= params.size.x || p.y >= params.size.y) return;
    for (int j = 0; j < params.levels; ++j) A[j] = sampleLevel(false, j + 1, p);
    float w[4] = float[4](0.0, 0.0, 0.0, 0.0);
    if (params.n == 1) {
        w[0] = 1.0;
    } else {
        for (int j = 1; j <= params.d; ++j) w[0] += dropAt(j);
        for (int i = 2; i < params.n; ++i) w[i - 1] = dropAt(i + params.d - 1);
        for (int j = params.n + params.d - 1; j <= params.levels; ++j) w[params.n - 1] += dropAt(j);
    }
    float sum = 0.0, weighted = 0.0;
    for (int i = 0; i < params.n; ++i) {
        sum += w[i];
        if (w[i] > 0.0) weighted += w[i] * sampleLevel(true, i + 1, p);
    }
    const float blended = sum > 0.0 ? weighted / sum : sampleLevel(true, 1, p);
    imageStore(s_image, p, vec4((1.0 - A[0]) + A[0] * blended));
}
