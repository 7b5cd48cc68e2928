#version 460
// Ray setup: both output images to "no entry" (0xFFFFFFFF) before the depth dispatch.
//   binding 0  storage image  r32ui entry face
//   binding 1  storage image  r32ui entry depth
// Local size 8x8; dispatch ceil(width / 8) x ceil(height / 8).

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0, r32ui) uniform writeonly uimage2D entryFace;
layout(set = 0, binding = 1, r32ui) uniform writeonly uimage2D entryDepth;

void main() {
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(entryFace)))) return;
    imageStore(entryFace, pixel, uvec4(0xFFFFFFFFu));
    imageStore(entryDepth, pixel, uvec4(0xFFFFFFFFu));
}
