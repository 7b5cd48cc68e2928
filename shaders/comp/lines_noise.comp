#version 460
#extension GL_GOOGLE_include_directive : require
// The black-and-white input noise of one pyramid level (whiteNoise in engine/lines/diffusion.cpp).
//   binding 0  storage image  r32f noise (written)
#include "lines_noise.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, r32f) uniform writeonly image2D noise_image;

// The parameters in a storage buffer, not push constants: lavapipe would compile the shader
// again at every dispatch and keep what it compiled (gpu/compute_pipeline.h).
layout(std430, set = 0, binding = 1) readonly buffer Params {
    uvec2 size;
    uint level;
    uint seed;
};

void main() {
    const uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(noise_image, ivec2(p), vec4(linesNoiseValue(p.x, p.y, level, seed)));
}
