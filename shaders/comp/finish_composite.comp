#version 460
#extension GL_GOOGLE_include_directive : require
// The last pass of a volume frame: the accumulation image over the background, as
// finishPixel in engine/volume/reference_marcher.cpp.
//   binding 0  storage buffer  MarchFrame
//   binding 1  uniform texel buffer  rgba32f transfer_table (maximum intensity needs it)
//   binding 2  storage image   rgba32f accumulation (read)
//   binding 3  storage image   rgba32f output colour (written)
#define MARCH_FRAME_BINDING 0
#define TRANSFER_TABLE_BINDING 1
#include "march_frame.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 2, rgba32f) uniform readonly image2D accumulation_image;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D output_image;

void main() {
    loadMarchFrame();
    const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (texel.x >= int(frame.mode_table_size.z) || texel.y >= int(frame.mode_table_size.w)) return;
    imageStore(output_image, texel, finishPixel(imageLoad(accumulation_image, texel)));
}
