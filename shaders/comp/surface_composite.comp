#version 460
#extension GL_GOOGLE_include_directive : require
// A peeled surface layer composited behind the accumulation image (front to back), as
// compositeSurfaceLayer in engine/volume/surface_layers.cpp.
//   binding 0  storage image   rgba32f accumulation (read and written)
//   binding 1  storage image   rgba32f layer colour, premultiplied (read)
#include "dispatch_parameters.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

DISPATCH_PARAMETERS(2) Params { uvec4 size; } params;
layout(set = 0, binding = 0, rgba32f) uniform image2D accumulation_image;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D color_image;

void main() {
    const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (texel.x >= int(params.size.x) || texel.y >= int(params.size.y)) return;
    const vec4 a = imageLoad(accumulation_image, texel);
    imageStore(accumulation_image, texel, a + (1.0 - a.a) * imageLoad(color_image, texel));
}
