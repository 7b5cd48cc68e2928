#version 460
#extension GL_GOOGLE_include_directive : require
// The ray interval (near, far) the volume renders in before the next surface layer, as
// rayIntervals in engine/volume/surface_layers.cpp: from the previous layer's depth (0 for
// the first) to the next layer's (infinity past the last).
//   binding 0  storage image   r32ui near depth bits (read; parameter flag)
//   binding 1  storage image   r32ui far depth bits (read; parameter flag)
//   binding 2  storage image   rg32f interval (written)
#include "dispatch_parameters.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

DISPATCH_PARAMETERS(3) Params { uvec4 size; } params;  // width, height, has near, has far
layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D near_image;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D far_image;
layout(set = 0, binding = 2, rg32f) uniform writeonly image2D interval_image;

void main() {
    const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (texel.x >= int(params.size.x) || texel.y >= int(params.size.y)) return;
    const float near = params.size.z != 0u ? uintBitsToFloat(imageLoad(near_image, texel).r) : 0.0;
    const float far = params.size.w != 0u ? uintBitsToFloat(imageLoad(far_image, texel).r) : uintBitsToFloat(0x7f800000u);
    imageStore(interval_image, texel, vec4(near, far, 0.0, 0.0));
}
