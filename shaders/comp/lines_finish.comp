#version 460
// The picture: line density through its transfer function, coloured by the four-level
// focus+context scheme (eq. 3.1), modulated by the coherent noise S (eq. 3.16), as densityImage,
// blendNoise and modulate in engine/lines/density.cpp and noise_compositing.cpp. S is the weighted sum of the context's
// and the focus' noise when each has its own pipeline (§3.4.3.5), else the one S with weight 1.
//   binding 0  storage image   rgba32f context tensor (L in alpha)
//   binding 1  storage image   rgba32f DOI sums (Σc·doi_c, Σc·doi_d, Σc·doi_s, L)
//   binding 2  storage image   r32f S of the context (or of the blended field)
//   binding 3  storage image   r32f S of the focus
//   binding 4  storage buffer  uint maxCount (fixed point)
//   binding 5  storage buffer  vec4 colour table[] (the colour transfer, over log density)
//   binding 6  storage image   rgba32f output colour
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
#include "lines_raster.glsl"
#include "four_level.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D context_image;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D doi_image;
layout(set = 0, binding = 2, r32f) uniform readonly image2D s_image;
layout(set = 0, binding = 3, r32f) uniform readonly image2D s_focus_image;
layout(std430, binding = 4) readonly buffer MaxCount { uint maxCount; };
layout(std430, binding = 5) readonly buffer Table { vec4 table[]; };
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D output_image;

DISPATCH_PARAMETERS(7) Params {
    ivec2 size;
    uint transfer;  // 0 linear, 1 log, 2 colour
    uint tableSize;
    vec4 background;   // rgb, w: gamma
    vec4 featureColour;    // rgb (doi_d, red), w: 1 with a focus
    vec4 setColour;        // rgb (doi_s, green)
    vec4 criterionColour;  // rgb (doi_c, yellow)
    vec2 noiseWeights; // of S and of the focus' S
};

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    const float L = imageLoad(context_image, p).w;
    const float maxL = float(maxCount) / LINES_FIXED_POINT_SCALE;
    vec3 colour = background.rgb;
    if (L > 0.0 && maxL > 0.0) {
        const float v = transfer == 0u ? min(1.0, L / maxL) : min(1.0, log(1.0 + L) / log(1.0 + maxL));
        colour = vec3(v);
        if (transfer == 2u) {
            const float x = clamp(v, 0.0, 1.0) * float(tableSize - 1u);
            const uint i = min(uint(x), tableSize - 2u);
            colour = mix(table[i].rgb, table[i + 1u].rgb, x - float(i)) * v;
        }
        if (featureColour.w > 0.0) {
            const vec3 doi = imageLoad(doi_image, p).xyz / L;
            colour = fourLevelColour(colour, doi, criterionColour.rgb, featureColour.rgb, setColour.rgb, max(v, 0.25));
        }
    }
    const float gamma = background.w;
    const float S = noiseWeights.x * imageLoad(s_image, p).r + noiseWeights.y * imageLoad(s_focus_image, p).r;
    colour *= gamma * clamp(S, 0.0, 1.0) + (1.0 - gamma);
    imageStore(output_image, p, vec4(colour, 1.0));
}
