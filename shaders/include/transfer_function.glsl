// Transfer-function evaluation shared by every volume pass; the same operations as
// engine/scene/transfer_function.cpp. The including shader defines
// TRANSFER_TABLE_BINDING (descriptor set 0) before including this file.
#ifndef FACETRAY_TRANSFER_FUNCTION_GLSL
#define FACETRAY_TRANSFER_FUNCTION_GLSL

#ifndef TRANSFER_TABLE_BINDING
#error "define TRANSFER_TABLE_BINDING before including transfer_function.glsl"
#endif

// RGBA entries (colour not premultiplied), entry i at normalised x = i / (entries - 1). A
// uniform texel buffer (rgba32f), not a storage buffer: every lane looks up its own entry,
// which llvmpipe fetches with one gather where a storage-buffer load is a loop over the lanes.
layout(set = 0, binding = TRANSFER_TABLE_BINDING) uniform samplerBuffer transfer_table;

// s_win = clamp01((s - s_min) / (s_max - s_min)), thesis Table 2.2.
float windowScalar(float s, float s_min, float inverse_window_width) {
    return clamp((s - s_min) * inverse_window_width, 0.0, 1.0);
}

// The table at normalised x, linearly interpolated between entries, clamped.
vec4 lookupTransferTable(float x, uint entries) {
    const float position = clamp(x, 0.0, 1.0) * float(entries - 1u);
    const float lower = min(floor(position), float(entries - 2u));
    const float f = position - lower;
    const uint i = uint(lower);
    const vec4 below = texelFetch(transfer_table, int(i));
    return below + (texelFetch(transfer_table, int(i + 1u)) - below) * f;
}

// 1 - (1 - a)^(step / unit_distance); exponent = step / unit_distance.
float correctOpacity(float alpha, float exponent) {
    return 1.0 - pow(1.0 - alpha, exponent);
}

#endif
