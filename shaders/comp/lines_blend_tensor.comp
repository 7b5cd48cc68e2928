#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// Focus and context tensors combined before diffusion (eq. 3.15), as blendTensors in
// engine/lines/tensor_accumulation.cpp.
//   binding 0  storage image  rgba32f context tensor (read)
//   binding 1  storage image  rgba32f focus tensor (read)
//   binding 2  storage image  rgba32f blended tensor (written)
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D context_image;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D focus_image;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D blended_image;

DISPATCH_PARAMETERS(3) Params {
    ivec2 size;
    float bContext;
    float bFocus;
    float norm;  // 1 / (bContext + bFocus), from the host
};

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(blended_image, p, (bContext * imageLoad(context_image, p) + bFocus * imageLoad(focus_image, p)) * norm);
}
