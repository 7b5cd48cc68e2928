#version 460
#extension GL_GOOGLE_include_directive : require
// The dispatch arguments of a later depth layer's ray setup: its own groups where a ray of
// the layer before goes on (check_traversal set the flag), none where none does, so that a
// layer no ray reaches costs no rasterising (vkCmdDispatchIndirect).
//   binding 0  storage buffer  uint raysGoOn          nonzero: some ray of the previous layer goes on
//   binding 1  storage buffer  uint arguments[8]      written: x, y, z of the depth and face
//                                                     dispatches at 0, of the resolve dispatch at 4
//   binding 2  storage buffer  the groups: uvec4 rasterise (x, y), uvec4 resolve (x, y)
// Local size 1; dispatch 1 group.
#include "dispatch_parameters.glsl"

layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;

layout(std430, set = 0, binding = 0) readonly buffer RaysGoOn { uint raysGoOn; };
layout(std430, set = 0, binding = 1) writeonly buffer Arguments { uint arguments[8]; };

DISPATCH_PARAMETERS(2) Params {
    uvec4 rasterise;
    uvec4 resolve;
} params;

void main() {
    const uint layers = raysGoOn != 0u ? 1u : 0u;
    arguments[0] = params.rasterise.x * layers;
    arguments[1] = params.rasterise.y * layers;
    arguments[2] = layers;
    arguments[4] = params.resolve.x * layers;
    arguments[5] = params.resolve.y * layers;
    arguments[6] = layers;
}
