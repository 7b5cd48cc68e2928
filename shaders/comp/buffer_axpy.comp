#version 460
#extension GL_GOOGLE_include_directive : require
// out[i] = a * x[i] + b * y[i] + c: the smallest pass that reads two buffers and writes
// one, used by the frame-graph tests to check ordering and barriers with real data.
#include "dispatch_parameters.glsl"
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer X { float x[]; };
layout(std430, binding = 1) readonly buffer Y { float y[]; };
layout(std430, binding = 2) writeonly buffer Out { float outValues[]; };

DISPATCH_PARAMETERS(3) Params {
    float a;
    float b;
    float c;
    uint count;
} params;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.count) return;
    outValues[i] = params.a * x[i] + params.b * y[i] + params.c;
}
