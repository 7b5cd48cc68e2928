#version 460
#extension GL_GOOGLE_include_directive : require
// One pass of depth peeling over surface triangles, threads (triangle, slice) looping over
// every n-th row of the triangle's pixel rectangle, n row slices so that no thread loops more
// than the driver lets it (engine/volume/surface_pass.h). Mode 0 keeps, per pixel, the
// nearest hit behind the previous layer (atomicMin of the depth's bits: positive floats order
// as their bits); mode 1, run after it, keeps the lowest triangle at exactly that depth, so
// ties resolve as in renderSurfaceLayersReference whatever order the threads run in.
//   binding 0  storage buffer  vec4 vertices[] (three per triangle: xyz, value)
//   binding 1  storage image   r32ui previous layer depth (read; parameter flag: none for layer 0)
//   binding 2  storage image   r32ui depth bits (atomic)
//   binding 3  storage image   r32ui triangle index (atomic, mode 1)
#include "surface.glsl"
#include "dispatch_parameters.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

struct Params {
    PackedCamera camera;
    uvec4 sizes;  // image width, height, triangle count, mode | (has previous layer << 1)
    uvec4 rows;   // x: row slices; dispatched (triangle groups, row slices)
};
DISPATCH_PARAMETERS(4) ParamsBuffer { Params values; } paramsBuffer;
Params params;  // copied at the start of main (dispatch_parameters.glsl)

layout(std430, set = 0, binding = 0) readonly buffer Vertices { vec4 vertices[]; };
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D previous_depth_image;
layout(set = 0, binding = 2, r32ui) uniform uimage2D depth_image;
layout(set = 0, binding = 3, r32ui) uniform uimage2D triangle_image;

// Continuous pixel coordinates of p (pixel centres at i + 0.5); false behind the eye.
bool projectToPixels(vec3 p, out vec2 pixel) {
    const PackedCamera c = params.camera;
    if (c.eye.w != 0.0) {
        const vec3 s = inverse(mat3(c.pixel_dx.xyz, c.pixel_dy.xyz, c.forward.xyz)) * (p - c.eye.xyz - c.corner.xyz);
        pixel = s.xy;
        return true;
    }
    const vec3 s = inverse(mat3(c.pixel_dx.xyz, c.pixel_dy.xyz, c.corner.xyz)) * (p - c.eye.xyz);
    pixel = s.xy / max(s.z, 1e-30);
    return s.z > 0.0;
}

void main() {
    params = paramsBuffer.values;
    const uint triangle = gl_GlobalInvocationID.x;
    if (triangle >= params.sizes.z) return;
    const vec3 v0 = vertices[3u * triangle].xyz, v1 = vertices[3u * triangle + 1u].xyz, v2 = vertices[3u * triangle + 2u].xyz;
    const ivec2 size = ivec2(params.sizes.xy);
    // The rectangle of pixels whose centres the triangle may cover, one pixel wider for
    // rounding; the whole image where a corner lies behind the eye.
    ivec2 lo = ivec2(0), hi = size - 1;
    vec2 p0, p1, p2;
    if (projectToPixels(v0, p0) && projectToPixels(v1, p1) && projectToPixels(v2, p2)) {
        lo = max(ivec2(floor(min(p0, min(p1, p2)) - 0.5)) - 1, ivec2(0));
        hi = min(ivec2(ceil(max(p0, max(p1, p2)) - 0.5)) + 1, size - 1);
    }
    const bool pick = (params.sizes.w & 1u) != 0u;
    const bool hasPrevious = (params.sizes.w & 2u) != 0u;
    // This thread's rows only (rowSlices in driver_loop_limit.h): the driver cuts longer loops short.
    const uint slice = gl_WorkGroupID.y, slices = params.rows.x;
    for (int y = lo.y + int(slice); y <= hi.y; y += int(slices))
        for (int x = lo.x; x <= hi.x; ++x) {
            const ivec2 texel = ivec2(x, y);
            float t, u, v;
            if (!intersectSurfaceTriangle(cameraRay(params.camera, uvec2(texel)), v0, v1, v2, t, u, v)) continue;
            const float previous = hasPrevious ? uintBitsToFloat(imageLoad(previous_depth_image, texel).r) : 0.0;
            if (!behindLayer(t, previous)) continue;
            if (!pick)
                imageAtomicMin(depth_image, texel, floatBitsToUint(t));
            else if (imageLoad(depth_image, texel).r == floatBitsToUint(t))
                imageAtomicMin(triangle_image, texel, triangle);
        }
}
