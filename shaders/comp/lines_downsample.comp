#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// One level of the tensor pyramid (tensorPyramid in engine/lines/tensor_pyramid.cpp): each
// texel averages the up-to-four texels of the finer level it covers.
//   binding 0  storage image  rgba32f finer level (read)
//   binding 1  storage image  rgba32f coarser level (written)
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D fine_image;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D coarse_image;

struct Params {
    uvec2 fineSize;
    uvec2 coarseSize;
};
DISPATCH_PARAMETERS(2) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

void main() {
    params = paramsBuffer.values;
    const uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= params.coarseSize.x || p.y >= params.coarseSize.y) return;
    vec4 sum = vec4(0.0);
    float n = 0.0;
    for (uint fy = 2u * p.y; fy < min(2u * p.y + 2u, params.fineSize.y); ++fy)
        for (uint fx = 2u * p.x; fx < min(2u * p.x + 2u, params.fineSize.x); ++fx) {
            sum += imageLoad(fine_image, ivec2(fx, fy));
            n += 1.0;
        }
    imageStore(coarse_image, ivec2(p), sum / n);
}
