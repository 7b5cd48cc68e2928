#version 460
#extension GL_GOOGLE_include_directive : require
// The colour of one peeled surface layer, a thread per pixel: the triangle surface_raster
// kept, shaded as shadeSurface in engine/volume/surface_layers.cpp (premultiplied).
//   binding 0  storage buffer  MarchFrame: camera, window
//   binding 1  uniform texel buffer  rgba32f transfer_table
//   binding 2  storage buffer  vec4 vertices[] (three per triangle: xyz, value)
//   binding 3  storage buffer  uint material_of[] (per triangle)
//   binding 4  storage buffer  SurfaceMaterial materials[] (vec4 colour, uvec4 flags)
//   binding 5  storage image   r32ui triangle index (read)
//   binding 6  storage image   rgba32f layer colour (written)
#define MARCH_FRAME_BINDING 0
#define TRANSFER_TABLE_BINDING 1
#include "march_frame.glsl"
#include "surface.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

struct SurfaceMaterial {
    vec4 color;   // rgb, opacity (not premultiplied)
    uvec4 flags;  // x: colour by value, y: shaded
};

layout(std430, set = 0, binding = 2) readonly buffer Vertices { vec4 vertices[]; };
layout(std430, set = 0, binding = 3) readonly buffer MaterialOf { uint material_of[]; };
layout(std430, set = 0, binding = 4) readonly buffer Materials { SurfaceMaterial materials[]; };
layout(set = 0, binding = 5, r32ui) uniform readonly uimage2D triangle_image;
layout(set = 0, binding = 6, rgba32f) uniform writeonly image2D color_image;

void main() {
    loadMarchFrame();
    const uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x >= frame.mode_table_size.z || pixel.y >= frame.mode_table_size.w) return;
    const ivec2 texel = ivec2(pixel);
    const uint triangle = imageLoad(triangle_image, texel).r;
    vec4 result = vec4(0.0);
    const Ray ray = cameraRay(frame.camera, pixel);
    float t, u, v;
    if (triangle != 0xffffffffu) {
        const vec4 c0 = vertices[3u * triangle], c1 = vertices[3u * triangle + 1u], c2 = vertices[3u * triangle + 2u];
        intersectSurfaceTriangle(ray, c0.xyz, c1.xyz, c2.xyz, t, u, v);
        const SurfaceMaterial material = materials[material_of[triangle]];
        vec3 rgb = material.color.rgb;
        if (material.flags.x != 0u) {
            const float value = (1.0 - u - v) * c0.w + u * c1.w + v * c2.w;
            rgb = lookupTransferTable(windowScalar(value, frame.window_and_step.x, frame.window_and_step.y),
                                      frame.mode_table_size.y).rgb;
        }
        if (material.flags.y != 0u) {
            const vec3 n = normalize(cross(c1.xyz - c0.xyz, c2.xyz - c0.xyz));
            rgb *= 0.3 + 0.7 * abs(dot(n, ray.direction));
        }
        result = vec4(material.color.a * rgb, material.color.a);
    }
    imageStore(color_image, texel, result);
}
