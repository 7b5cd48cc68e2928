#version 460
#extension GL_GOOGLE_include_directive : require
// The splat overview's image, a thread per pixel: its tile's splats front to back, Gaussian
// footprints, until the transparency falls below the termination; as renderSplatsReference
// in engine/volume/splat_overview.cpp. One dispatch blends at most params.tiles.z entries of
// each tile's list, from entry params.tiles.y on, after what the dispatches before it left in
// the image: the driver cuts longer loops short (engine/volume/splat_overview_pass.h).
//   binding 0  storage buffer  MarchFrame: termination, image size
//   binding 1  uniform texel buffer  rgba32f transfer_table (not read; march_frame.glsl declares it)
//   binding 2  storage buffer  vec4 screen[]      per sorted splat
//   binding 3  storage buffer  vec4 colors[]      per sorted splat (splat_classify)
//   binding 4  storage buffer  uint tile_start[]  per tile, then the total
//   binding 5  storage buffer  uint tile_splats[] sorted splat indices per tile
//   binding 6  storage image   rgba32f accumulation (written; read by every dispatch but the first)
#define MARCH_FRAME_BINDING 0
#define TRANSFER_TABLE_BINDING 1
#include "march_frame.glsl"
#include "dispatch_parameters.glsl"

const uint SPLAT_TILE_SIZE = 16u;
const float SPLAT_CUTOFF_SIGMAS = 2.5;

layout(local_size_x = 16, local_size_y = 16, local_size_z = 1) in;

struct Params { uvec4 tiles; };  // x: tiles per row, y: first entry, z: entries
DISPATCH_PARAMETERS(7) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

layout(std430, set = 0, binding = 2) readonly buffer Screen { vec4 screen[]; };
layout(std430, set = 0, binding = 3) readonly buffer Colors { vec4 colors[]; };
layout(std430, set = 0, binding = 4) readonly buffer TileStart { uint tile_start[]; };
layout(std430, set = 0, binding = 5) readonly buffer TileSplats { uint tile_splats[]; };
layout(set = 0, binding = 6, rgba32f) uniform image2D accumulation_image;

void main() {
    params = paramsBuffer.values;
    loadMarchFrame();
    const uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x >= frame.mode_table_size.z || pixel.y >= frame.mode_table_size.w) return;
    const uint tile = (pixel.y / SPLAT_TILE_SIZE) * params.tiles.x + pixel.x / SPLAT_TILE_SIZE;
    const vec2 centre = vec2(pixel) + 0.5;
    const float termination = frame.background_and_termination.w;
    const uint first = tile_start[tile] + params.tiles.y;
    const uint end = min(tile_start[tile + 1u], first + params.tiles.z);
    vec3 color = vec3(0.0);
    float transmittance = 1.0;
    if (params.tiles.y > 0u) {
        // A later chunk of the list goes on from the earlier ones' colour and transparency.
        if (first >= end) return;
        const vec4 before = imageLoad(accumulation_image, ivec2(pixel));
        color = before.rgb;
        transmittance = 1.0 - before.a;
    }
    for (uint k = first; k < end && transmittance >= termination; ++k) {
        const uint i = tile_splats[k];
        const vec4 s = screen[i];
        const vec2 d = centre - s.xy;
        const float r2 = dot(d, d) / (s.z * s.z);
        if (r2 > SPLAT_CUTOFF_SIGMAS * SPLAT_CUTOFF_SIGMAS) continue;
        const float alpha = colors[i].a * exp(-0.5 * r2);
        color += transmittance * alpha * colors[i].rgb;
        transmittance *= 1.0 - alpha;
    }
    imageStore(accumulation_image, ivec2(pixel), vec4(color, 1.0 - transmittance));
}
