#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// The black-and-white input noise of one pyramid level (whiteNoise in engine/lines/diffusion.cpp).
//   binding 0  storage image  r32f noise (written)
#include "lines_noise.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, r32f) uniform writeonly image2D noise_image;

DISPATCH_PARAMETERS(1) Params {
    uvec2 size;
    uint level;
    uint seed;
};

void main() {
    const uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(noise_image, ivec2(p), vec4(linesNoiseValue(p.x, p.y, level, seed)));
}
