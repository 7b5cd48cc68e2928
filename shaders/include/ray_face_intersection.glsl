// Watertight ray-triangle intersection: the same operations in the same order as
// engine/volume/ray_face_intersection.h (read the rules there). `precise` keeps the
// compiler from fusing or reordering them, so a shared edge evaluates identically in
// both triangles and Kahan's difference of products keeps its exact sign.
#ifndef FACETRAY_RAY_FACE_INTERSECTION_GLSL
#define FACETRAY_RAY_FACE_INTERSECTION_GLSL

struct ShearedRay {
    vec3 origin;
    int kx, ky, kz;
    float sx, sy, sz;
};

ShearedRay shearRay(vec3 origin, vec3 direction) {
    const vec3 a = abs(direction);
    const int kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (direction[kz] < 0.0) {  // keeps the winding of the 2D frame
        const int swapped = kx;
        kx = ky;
        ky = swapped;
    }
    precise float sx = direction[kx] / direction[kz];
    precise float sy = direction[ky] / direction[kz];
    precise float sz = 1.0 / direction[kz];
    return ShearedRay(origin, kx, ky, kz, sx, sy, sz);
}

// a * b - c * d with a correctly signed result (Kahan; relative error below 2 ulp).
float differenceOfProducts(float a, float b, float c, float d) {
    precise float w = c * d;
    precise float e = fma(-c, d, w);
    precise float f = fma(a, b, -w);
    precise float r = f + e;
    return r;
}

// p.x q.y - p.y q.x for two vertices in the ray's sheared frame: positive where the ray passes
// to the left of p -> q (seen along the ray), with its exact sign.
float edgeFunction(vec3 p, vec3 q) { return differenceOfProducts(p.x, q.y, p.y, q.x); }

// The triangle in the ray's sheared frame: the edge functions (u, v, w), for the hit test and
// the barycentric weights, and the sheared depths of the vertices.
struct ShearedTriangle {
    float u, v, w;
    float za, zb, zc;
};

// One vertex in the ray's sheared frame: (x, y, z) with the ray along +z. A vertex shared by
// several triangles is transformed once and passed to shearedTriangle for each.
vec3 shearVertex(ShearedRay ray, vec3 p) {
    precise vec3 a = p - ray.origin;
    precise float x = a[ray.kx] - ray.sx * a[ray.kz];
    precise float y = a[ray.ky] - ray.sy * a[ray.kz];
    precise float z = ray.sz * a[ray.kz];
    return vec3(x, y, z);
}

ShearedTriangle shearedTriangle(vec3 a, vec3 b, vec3 c) {
    return ShearedTriangle(differenceOfProducts(c.x, b.y, c.y, b.x), differenceOfProducts(a.x, c.y, a.y, c.x),
                           differenceOfProducts(b.x, a.y, b.y, a.x), a.z, b.z, c.z);
}

// The hit test of intersectAlongNormal on vertices already in the sheared frame.
bool intersectSheared(vec3 a, vec3 b, vec3 c, out float t) {
    t = 0.0;
    const ShearedTriangle s = shearedTriangle(a, b, c);
    // In the sheared frame dot(n, d) > 0 makes all three edge functions non-positive.
    if (s.u > 0.0 || s.v > 0.0 || s.w > 0.0) return false;
    precise float det = s.u + s.v + s.w;
    if (det == 0.0) return false;
    precise float tScaled = s.u * s.za + s.v * s.zb + s.w * s.zc;
    t = tScaled / det;
    return true;
}

// t of the hit where the ray moves along cross(p1 - p0, p2 - p0); false otherwise.
bool intersectAlongNormal(ShearedRay ray, vec3 p0, vec3 p1, vec3 p2, out float t) {
    return intersectSheared(shearVertex(ray, p0), shearVertex(ray, p1), shearVertex(ray, p2), t);
}

#endif
