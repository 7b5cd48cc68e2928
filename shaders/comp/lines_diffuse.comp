#version 460
#extension GL_GOOGLE_include_directive : require
#include "dispatch_parameters.glsl"
// One explicit step of line-orientation driven diffusion with contrast enhancement
// (eq. 3.9-3.11), the flux form of diffusionStep in engine/lines/diffusion.cpp: the flux
// through each face between pixels from the face-averaged D, zero on the border.
//   binding 0  storage image  rgba32f D (a, b, c, 0) (read)
//   binding 1  storage image  r32f u (read)
//   binding 2  storage image  r32f u after the step (written)
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D diffusion_image;
layout(set = 0, binding = 1, r32f) uniform readonly image2D u_image;
layout(set = 0, binding = 2, r32f) uniform writeonly image2D out_image;

struct Params {
    ivec2 size;
    float dt;
    float contrast;
};
DISPATCH_PARAMETERS(3) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

// Flux across the face between two pixels with values u0 and u1 (in the face's normal
// direction): the normal coefficient (a or c) and b averaged over both pixels, the tangential
// derivative from the four values beside the face (plus and minus side).
float faceFlux(vec4 d0, vec4 d1, float normal0, float normal1, float u0, float u1, float plus0, float plus1, float minus0,
               float minus1) {
    const float normal = 0.5 * (normal0 + normal1);
    const float b = 0.5 * (d0.y + d1.y);
    const float tangential = 0.25 * (plus0 + plus1 - minus0 - minus1);
    return normal * (u1 - u0) + b * tangential;
}

// Each invocation steps a run of RUN pixels along x, so that neighbouring pixels share the
// loads of u and D (the stencil is bound by loads on lavapipe).
const int RUN = 4;  // kDiffusionRun in engine/lines/diffusion_pass.cpp

void main() {
    params = paramsBuffer.values;
    const ivec2 first = ivec2(gl_GlobalInvocationID.x * RUN, gl_GlobalInvocationID.y);
    if (first.x >= params.size.x || first.y >= params.size.y) return;
    // Rows y-1, y, y+1 of u over the run and one pixel either side, clamped at the border;
    // D on the run's row (with one pixel either side) and above and below it.
    float u[3][RUN + 2];
    vec4 d[RUN + 2], dn[RUN], ds[RUN];
    for (int i = 0; i < RUN + 2; ++i) {
        const int x = clamp(first.x + i - 1, 0, params.size.x - 1);
        for (int j = 0; j < 3; ++j) u[j][i] = imageLoad(u_image, ivec2(x, clamp(first.y + j - 1, 0, params.size.y - 1))).r;
        d[i] = imageLoad(diffusion_image, ivec2(x, first.y));
    }
    const bool hasNorth = first.y > 0, hasSouth = first.y + 1 < params.size.y;
    for (int i = 0; i < RUN; ++i) {
        const int x = min(first.x + i, params.size.x - 1);
        dn[i] = hasNorth ? imageLoad(diffusion_image, ivec2(x, first.y - 1)) : vec4(0.0);
        ds[i] = hasSouth ? imageLoad(diffusion_image, ivec2(x, first.y + 1)) : vec4(0.0);
    }
    for (int i = 0; i < RUN; ++i) {
        const int x = first.x + i;
        if (x >= params.size.x) return;
        const int c = i + 1;  // this pixel's index in u and d
        const vec4 dc = d[c];
        // x faces: a (u[x+1] - u[x]) + b u_y; y faces: c (u[y+1] - u[y]) + b u_x (diffusionStep).
        const float east = x + 1 < params.size.x
                               ? faceFlux(dc, d[c + 1], dc.x, d[c + 1].x, u[1][c], u[1][c + 1], u[2][c], u[2][c + 1], u[0][c], u[0][c + 1])
                               : 0.0;
        const float west = x > 0 ? faceFlux(d[c - 1], dc, d[c - 1].x, dc.x, u[1][c - 1], u[1][c], u[2][c - 1], u[2][c], u[0][c - 1], u[0][c])
                                 : 0.0;
        const float south = hasSouth ? faceFlux(dc, ds[i], dc.z, ds[i].z, u[1][c], u[2][c], u[1][c + 1], u[2][c + 1], u[1][c - 1], u[2][c - 1])
                                     : 0.0;
        const float north = hasNorth ? faceFlux(dn[i], dc, dn[i].z, dc.z, u[0][c], u[1][c], u[0][c + 1], u[1][c + 1], u[0][c - 1], u[1][c - 1])
                                     : 0.0;
        const float divergence = (east - west) + (south - north);
        const float v = u[1][c];
        const float e = 2.0 * v - 1.0;
        const float f = params.contrast * (e - e * e * e);
        imageStore(out_image, ivec2(x, first.y), vec4(v + params.dt * (f + divergence)));
    }
}
