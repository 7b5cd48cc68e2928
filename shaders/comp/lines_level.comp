#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// Per pyramid level: the diffusion tensor D = O / L (diffusionTensor in
// engine/lines/diffusion.cpp) and the fractional anisotropy (fractionalAnisotropy in
// engine/lines/tensor_pyramid.cpp).
//   binding 0  storage image  rgba32f tensor level (read)
//   binding 1  storage image  rgba32f D (a, b, c, 0) (written)
//   binding 2  storage image  r32f anisotropy (written)
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D tensor_image;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D diffusion_image;
layout(set = 0, binding = 2, r32f) uniform writeonly image2D anisotropy_image;

DISPATCH_PARAMETERS(3) Params {
    uvec2 size;
};

void main() {
    const uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= size.x || p.y >= size.y) return;
    const vec4 t = imageLoad(tensor_image, ivec2(p));
    const float inverse = t.w > 0.0 ? 1.0 / t.w : 0.0;
    imageStore(diffusion_image, ivec2(p), vec4(t.xyz * inverse, 0.0));
    const float trace = t.x + t.z;
    const float half_ = 0.5 * (t.x - t.z);
    const float fa = trace > 0.0 ? min(1.0, 2.0 * sqrt(half_ * half_ + t.y * t.y) / trace) : 0.0;
    imageStore(anisotropy_image, ivec2(p), vec4(fa));
}
