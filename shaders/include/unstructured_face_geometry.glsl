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

// The weights from vertices already in the ray's sheared frame (shearVertex).
vec3 shearedTriangleWeights(vec3 a, vec3 b, vec3 c) {
    const ShearedTriangle s = shearedTriangle(a, b, c);
    precise float inverse = 1.0 / (s.u + s.v + s.w);
    precise vec3 weights = vec3(s.u * inverse, s.v * inverse, s.w * inverse);
    return weights;
}

vec3 triangleWeights(ShearedRay ray, vec3 p0, vec3 p1, vec3 p2) {
    return shearedTriangleWeights(shearVertex(ray, p0), shearVertex(ray, p1), shearVertex(ray, p2));
}

#endif
