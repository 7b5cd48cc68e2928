#version 460
#extension GL_GOOGLE_include_directive : require
// The colour and peak opacity of every splat of the overview, a thread per sorted splat, as
// splatColor in engine/volume/splat_overview.cpp. Only this pass reruns for a new time step.
//   binding 0  storage buffer  MarchFrame
//   binding 1  uniform texel buffer  rgba32f transfer_table
//   binding 2  storage buffer  vec4 screen[]  (pixel x, y, sigma, world diameter) per sorted splat
//   binding 3  storage buffer  uint cell[]    per sorted splat
//   binding 4  storage buffer  vec2 values[]  (scalar, DOI) per cell
//   binding 5  storage buffer  vec4 colors[]  per sorted splat (written; not premultiplied)
#define MARCH_FRAME_BINDING 0
#define TRANSFER_TABLE_BINDING 1
#include "march_frame.glsl"
#include "dispatch_parameters.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

DISPATCH_PARAMETERS(6) Params {
    uvec4 counts;  // x: splats
    vec4 context;  // rgb: context colour, a: context opacity
} params;

layout(std430, set = 0, binding = 2) readonly buffer Screen { vec4 screen[]; };
layout(std430, set = 0, binding = 3) readonly buffer Cell { uint cell[]; };
layout(std430, set = 0, binding = 4) readonly buffer Values { vec2 values[]; };
layout(std430, set = 0, binding = 5) writeonly buffer Colors { vec4 colors[]; };

void main() {
    loadMarchFrame();
    const uint i = gl_GlobalInvocationID.x;
    if (i >= params.counts.x) return;
    const vec2 v = values[cell[i]];
    const vec4 c = lookupTransferTable(windowScalar(v.x, frame.window_and_step.x, frame.window_and_step.y),
                                       frame.mode_table_size.y);
    const float exponent = screen[i].w * frame.window_and_step.z / frame.window_and_step.w;
    const float focusAlpha = 1.0 - pow(1.0 - min(c.a, 1.0), exponent);
    const float d = clamp(v.y, 0.0, 1.0);
    colors[i] = vec4(mix(params.context.rgb, c.rgb, d), mix(params.context.a, focusAlpha, d));
}
