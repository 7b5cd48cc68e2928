#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// The memory-bandwidth bound of one diffusion step: the same images as lines_diffuse.comp
// (D and u read once per pixel, u written once) without the stencil's neighbours and
// arithmetic. `keep` is 0 at run time; the compiler cannot know it, so the reads stay.
//   binding 0  storage image  rgba32f D (read)
//   binding 1  storage image  r32f u (read)
//   binding 2  storage image  r32f u (written)
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D diffusion_image;
layout(set = 0, binding = 1, r32f) uniform readonly image2D u_image;
layout(set = 0, binding = 2, r32f) uniform writeonly image2D out_image;

struct Params {
    ivec2 size;
    float keep;
    float unused;
};
DISPATCH_PARAMETERS(3) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

void main() {
    params = paramsBuffer.values;
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= params.size.x || p.y >= params.size.y) return;
    const vec4 d = imageLoad(diffusion_image, p);
    imageStore(out_image, p, vec4(imageLoad(u_image, p).r + params.keep * (d.x + d.y + d.z)));
}
