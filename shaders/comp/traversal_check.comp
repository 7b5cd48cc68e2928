#version 460
#extension GL_GOOGLE_include_directive : require
// Counts the rays of one brick and depth layer whose traversal failed (exit_depth holds
// kStepLimitExceeded 0xFFFFFFFE, kExitNotFound 0xFFFFFFFD or kLoopCut 0xFFFFFFFC,
// engine/volume/unstructured_params.h),
// so the host can report the brick instead of showing a silently wrong picture, and marks
// the tiles of the rays that go on to the next layer (its ray setup looks only there, and
// dispatches nothing where no ray goes on: ray_setup_arguments.comp).
//   binding 0  storage image   r32ui exit_depth (read)
//   binding 1  storage buffer  uint failures[] (per brick and layer TRAVERSAL_CHECK_WORDS words:
//                                                 failed rays, of them step limits, a failed pixel x | y << 16;
//                                                 the traversal writes the words after those; the last
//                                                 word counts the loop cuts)
//   binding 2  storage image   r32ui next layer tiles, cleared to 0: 1 where a pixel of the
//                                                 8x8 tile (kLayerTileSize) goes on (a finite exit depth)
//   binding 3  storage buffer  uint raysGoOn, cleared to 0: 1 where any pixel goes on
#include "dispatch_parameters.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0, r32ui) uniform readonly uimage2D exit_depth;
layout(std430, set = 0, binding = 1) buffer Failures { uint failures[]; };
layout(set = 0, binding = 2, r32ui) uniform writeonly uimage2D nextLayerTiles;
layout(std430, set = 0, binding = 3) writeonly buffer RaysGoOn { uint raysGoOn; };

const uint TRAVERSAL_CHECK_WORDS = 32u;  // kTraversalCheckWords of traversal_check_pass.h

DISPATCH_PARAMETERS(4) Params {
    ivec4 rect;  // the pixels the traversal dispatched: x0, y0, x1, y1 inclusive
    uint slot;
} params;

// Local size 8x8; dispatch over the rectangle.
void main() {
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) + params.rect.xy;
    if (any(greaterThan(pixel, params.rect.zw))) return;
    const uint depth = imageLoad(exit_depth, ivec2(pixel)).r;
    if (depth < 0x7F800000u) {  // finite: the ray goes on
        imageStore(nextLayerTiles, pixel / 8, uvec4(1u));
        raysGoOn = 1u;
    }
    if (depth != 0xFFFFFFFEu && depth != 0xFFFFFFFDu && depth != 0xFFFFFFFCu) return;
    const uint base = TRAVERSAL_CHECK_WORDS * params.slot;
    // The first failure of the slot names its pixel (one to reproduce on the host).
    if (atomicAdd(failures[base], 1u) == 0u) failures[base + 2u] = uint(pixel.x) | (uint(pixel.y) << 16);
    if (depth == 0xFFFFFFFEu) atomicAdd(failures[base + 1u], 1u);
    if (depth == 0xFFFFFFFCu) atomicAdd(failures[base + TRAVERSAL_CHECK_WORDS - 1u], 1u);
}
