// What the traversal needs of a TSFSL face besides the watertight triangle test of
// ray_face_intersection.h: its triangles in the stored orientation, the bounding-sphere
// early-out for fans (thesis §2.4.2.3) and barycentric weights of a hit.
// shaders/include/unstructured_face_geometry.glsl performs the same operations.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "volume/ray_face_intersection.h"

namespace facetray::volume {

// The triangles of the face record at `address` (docs/tsfsl-layout.md), in the stored
// orientation: 1 for a triangle, 2 for a quad ((v0, v1, v2), (v0, v2, v3)), n for a fan of
// ring n ((centroid, ring[i], ring[i + 1 mod n])).
uint32_t faceTriangleCount(uint32_t header);
glm::uvec3 faceTriangle(std::span<const uint32_t> words, uint32_t address, uint32_t header, uint32_t i);

// The triangles share the face's first vertex word, the apex (v0, or a fan's centroid):
// triangle i is (apex, ring[i], ring[ringVertexAfter(i)]), so walking them meets each vertex
// once. faceRingWord is the word of ring[0]: after the apex, and in a fan after the radius too.
inline uint32_t faceRingWord(uint32_t address, bool fan) { return address + (fan ? 3u : 2u); }
// i + 1, except that the last triangle of a fan closes the ring at ring[0].
inline uint32_t ringVertexAfter(uint32_t i, uint32_t triangles, bool fan) {
    return fan && i + 1u == triangles ? 0u : i + 1u;
}

inline glm::vec3 vertexPosition(std::span<const float> vertices, uint32_t v) {
    return {vertices[3 * size_t(v)], vertices[3 * size_t(v) + 1], vertices[3 * size_t(v) + 2]};
}

// False when the ray line certainly misses the sphere (centroid, r2); conservative by a
// margin relative to the squared distance of the centroid from the ray origin.
bool raySphereMayHit(const scene::Ray& ray, const glm::vec3& centroid, float radiusSquared);

// Barycentric weights (of p0, p1, p2) of the point where the ray crosses the triangle's
// plane, from the same sheared-frame edge functions as intersectAlongNormal (either winding).
glm::vec3 triangleWeights(const ShearedRay& ray, const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

}  // namespace facetray::volume
