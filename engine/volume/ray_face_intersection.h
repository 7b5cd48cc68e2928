// Watertight ray-triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1) 2013), shared by the ray setup and the TSFSL traversal.
// shaders/include/ray_face_intersection.glsl performs the same operations in GLSL.
//
// Why watertight: the ray is sheared so it runs along +z, every vertex is transformed to
// that 2D frame once per ray, and the three edge functions are 2D orientation tests on
// those points. An edge shared by two triangles gives bit-for-bit the negated value in
// the other triangle, and each edge function is evaluated with Kahan's difference of
// products (fma), so its sign is exact. Edges and vertices count as inside, so a ray
// through a shared edge or vertex hits at least one of the triangles around it.
//
// Side rule: a triangle (p0, p1, p2) reports a hit only where the ray moves along its
// right-hand-rule normal n = cross(p1 - p0, p2 - p0), dot(n, d) > 0. Pass (p0, p2, p1) for
// the other side: the edge functions are then exactly negated, so the two sides agree.
// Rays in the triangle's plane (edge-on) never hit.
#pragma once

#include <cmath>
#include <utility>

#include <glm/glm.hpp>

namespace facetray::volume {

// Per-ray constants of the shear (kz: the dominant axis of the direction).
struct ShearedRay {
    glm::vec3 origin;
    int kx, ky, kz;
    float sx, sy, sz;
};

inline ShearedRay shearRay(const glm::vec3& origin, const glm::vec3& direction) {
    const glm::vec3 a = glm::abs(direction);
    int kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (direction[kz] < 0.0f) std::swap(kx, ky);  // keeps the winding of the 2D frame
    return {origin, kx, ky, kz, direction[kx] / direction[kz], direction[ky] / direction[kz], 1.0f / direction[kz]};
}

// a * b - c * d with a correctly signed result (Kahan; relative error below 2 ulp).
inline float differenceOfProducts(float a, float b, float c, float d) {
    const float w = c * d;
    const float e = std::fma(-c, d, w);
    const float f = std::fma(a, b, -w);
    return f + e;
}

// The triangle in the ray's sheared frame: the three edge functions (u, v, w), which give
// both the hit test and the barycentric weights, and the sheared depths of the vertices.
struct ShearedTriangle {
    float u, v, w;
    float za, zb, zc;
};

// One vertex in the ray's sheared frame: (x, y, z) with the ray along +z.
inline glm::vec3 shearVertex(const ShearedRay& ray, const glm::vec3& p) {
    const glm::vec3 a = p - ray.origin;
    return {a[ray.kx] - ray.sx * a[ray.kz], a[ray.ky] - ray.sy * a[ray.kz], ray.sz * a[ray.kz]};
}

// p.x q.y - p.y q.x of two sheared vertices, with its exact sign: positive where the ray passes
// to the left of p -> q, seen along the ray.
inline float edgeFunction(const glm::vec3& p, const glm::vec3& q) { return differenceOfProducts(p.x, q.y, p.y, q.x); }

inline ShearedTriangle shearTriangle(const ShearedRay& ray, const glm::vec3& p0, const glm::vec3& p1,
                                     const glm::vec3& p2) {
    const glm::vec3 a = shearVertex(ray, p0), b = shearVertex(ray, p1), c = shearVertex(ray, p2);
    return {differenceOfProducts(c.x, b.y, c.y, b.x), differenceOfProducts(a.x, c.y, a.y, c.x),
            differenceOfProducts(b.x, a.y, b.y, a.x), a.z, b.z, c.z};
}

// Ray parameter t of the hit (along the direction shearRay was given; unit length gives
// distances), or false when the ray misses or crosses against the normal.
inline bool intersectAlongNormal(const ShearedRay& ray, const glm::vec3& p0, const glm::vec3& p1,
                                 const glm::vec3& p2, float& t) {
    const ShearedTriangle s = shearTriangle(ray, p0, p1, p2);
    // In the sheared frame dot(n, d) > 0 makes all three edge functions non-positive.
    if (s.u > 0.0f || s.v > 0.0f || s.w > 0.0f) return false;
    const float det = s.u + s.v + s.w;
    if (det == 0.0f) return false;
    const float tScaled = s.u * s.za + s.v * s.zb + s.w * s.zc;
    t = tScaled / det;
    return true;
}

}  // namespace facetray::volume
