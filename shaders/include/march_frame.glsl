// The per-frame parameters every volume pass reads (engine/volume/march_params.h, MarchFrame)
// and finishPixel. Every member is a vec4, so std430 and C++ layouts agree. The
// including shader defines MARCH_FRAME_BINDING and TRANSFER_TABLE_BINDING (descriptor set 0).
#ifndef FACETRAY_MARCH_FRAME_GLSL
#define FACETRAY_MARCH_FRAME_GLSL

#include "camera.glsl"
#include "transfer_function.glsl"

#ifndef MARCH_FRAME_BINDING
#error "define MARCH_FRAME_BINDING before including march_frame.glsl"
#endif

const uint MARCH_MODE_EMISSION_ABSORPTION = 0u;
const uint MARCH_MODE_MAXIMUM_INTENSITY = 1u;
const uint MARCH_MODE_ISO_SURFACE = 2u;

struct MarchFrameValues {
    PackedCamera camera;
    vec4 window_and_step;             // s_min, 1 / (s_max - s_min), step / unit_distance, step
    vec4 background_and_termination;  // background rgb, termination transmittance
    uvec4 mode_table_size;            // mode, transfer table entries, image width, height
    vec4 optics;                      // f_alpha, c_l, boundary c_alpha, silhouette exponent p
    vec4 boundary;                    // boundary colour b_c, boundary style
};

// Once per frame (160 bytes), in a storage buffer for the reason dispatch_parameters.glsl gives.
layout(std430, set = 0, binding = MARCH_FRAME_BINDING) readonly buffer MarchFrame { MarchFrameValues values; } frameBuffer;

// What the passes read: a copy that loadMarchFrame() makes at the start of main. llvmpipe loads
// a storage-buffer member lane by lane (a loop over the lanes) wherever it is read, in every
// iteration of a shader's loops; a copy lives in registers.
MarchFrameValues frame;
void loadMarchFrame() { frame = frameBuffer.values; }

// The compositing mode (MARCH_MODE_*) and the boundary style (BOUNDARY_* of optical_model.glsl)
// as the passes test them: the frame's values, or specialization constants where the
// including shader defines COMPOSITING_MODE and BOUNDARY_STYLE first (branches on a runtime
// value cost both sides on CPU drivers).
#ifndef COMPOSITING_MODE
#define COMPOSITING_MODE frame.mode_table_size.x
#endif
#ifndef BOUNDARY_STYLE
#define BOUNDARY_STYLE uint(frame.boundary.w)
#endif

// Output colour over the background from an accumulation pixel (see
// engine/volume/reference_marcher.h, finishPixel).
vec4 finishPixel(vec4 accumulation) {
    const vec3 background = frame.background_and_termination.xyz;
    if (COMPOSITING_MODE != MARCH_MODE_MAXIMUM_INTENSITY)
        return vec4(accumulation.rgb + (1.0 - accumulation.a) * background, accumulation.a);
    if (accumulation.a == 0.0) return vec4(background, 0.0);
    const vec4 c = lookupTransferTable(accumulation.r, frame.mode_table_size.y);
    return vec4(c.a * c.rgb + (1.0 - c.a) * background, c.a);
}

#endif
