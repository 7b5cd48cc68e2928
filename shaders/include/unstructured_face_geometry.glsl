// The fan bounding-sphere early-out and hit weights of
// engine/volume/unstructured_face_geometry.cpp, same operations in the same order.
// Include after camera.glsl and ray_face_intersection.glsl.
#ifndef FACETRAY_UNSTRUCTURED_FACE_GEOMETRY_GLSL
#define FACETRAY_UNSTRUCTURED_FACE_GEOMETRY_GLSL

bool raySphereMayHit(Ray ray, vec3 sphereCentre, float radiusSquared) {
    precise vec3 offset = sphereCentre - ray.origin;
    precise vec3 across = cross(offset, ray.direction);
    precise float distanceSquared = dot(across, across);
    precise float margin = radiusSquared + 1.0e-6 * dot(offset, offset);
    return distanceSquared <= margin;
}

vec3 triangleWeights(ShearedRay ray, vec3 p0, vec3 p1, vec3 p2) {
    precise vec3 a = p0 - ray.origin;
    precise vec3 b = p1 - ray.origin;
    precise vec3 c = p2 - ray.origin;
    precise float ax = a[ray.kx] - ray.sx * a[ray.kz];
    precise float ay = a[ray.ky] - ray.sy * a[ray.kz];
    precise float bx = b[ray.kx] - ray.sx * b[ray.kz];
    precise float by = b[ray.ky] - ray.sy * b[ray.kz];
    precise float cx = c[ray.kx] - ray.sx * c[ray.kz];
    precise float cy = c[ray.ky] - ray.sy * c[ray.kz];
    const float u = differenceOfProducts(cx, by, cy, bx);
    const float v = differenceOfProducts(ax, cy, ay, cx);
    const float w = differenceOfProducts(bx, ay, by, ax);
    precise float inverse = 1.0 / (u + v + w);
    precise vec3 weights = vec3(u * inverse, v * inverse, w * inverse);
    return weights;
}

#endif
