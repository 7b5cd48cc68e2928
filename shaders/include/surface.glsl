// Surface triangles as engine/volume/surface_layers.cpp reads them: ray-triangle
// intersection and the depth-peeling margin, in the same float operations.
#ifndef FACETRAY_SURFACE_GLSL
#define FACETRAY_SURFACE_GLSL

#include "camera.glsl"

// Möller-Trumbore: true with t and the barycentrics (u, v) of vertices 1 and 2.
bool intersectSurfaceTriangle(Ray ray, vec3 v0, vec3 v1, vec3 v2, out float t, out float u, out float v) {
    t = 0.0;
    v = 0.0;
    const vec3 e1 = v1 - v0, e2 = v2 - v0;
    const vec3 p = cross(ray.direction, e2);
    const float det = dot(e1, p);
    u = 0.0;
    if (det == 0.0) return false;
    const float inverse = 1.0 / det;
    const vec3 s = ray.origin - v0;
    u = dot(s, p) * inverse;
    if (!(u >= 0.0 && u <= 1.0)) return false;
    const vec3 q = cross(s, e1);
    v = dot(ray.direction, q) * inverse;
    if (!(v >= 0.0 && u + v <= 1.0)) return false;
    t = dot(e2, q) * inverse;
    return t > 0.0;
}

bool behindLayer(float t, float previousDepth) {
    return t > previousDepth + 1e-5 * max(previousDepth, 1.0);
}

#endif
