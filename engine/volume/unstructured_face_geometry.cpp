#include "volume/unstructured_face_geometry.h"

#include "mesh/tsfsl/layout.h"

namespace facetray::volume {

namespace tsfsl = mesh::tsfsl;

uint32_t faceTriangleCount(uint32_t header) {
    const uint32_t size = tsfsl::sizeOf(header);
    return size > tsfsl::kMaxPlainVertices ? size - tsfsl::kFanExtraWords : size - 2u;
}

glm::uvec3 faceTriangle(std::span<const uint32_t> words, uint32_t address, uint32_t header, uint32_t i) {
    const bool fan = tsfsl::sizeOf(header) > tsfsl::kMaxPlainVertices;
    const uint32_t ring = faceRingWord(address, fan);
    return {words[address + 1u], words[ring + i], words[ring + ringVertexAfter(i, faceTriangleCount(header), fan)]};
}

bool raySphereMayHit(const scene::Ray& ray, const glm::vec3& centroid, float radiusSquared) {
    const glm::vec3 offset = centroid - ray.origin;
    const glm::vec3 across = glm::cross(offset, ray.direction);
    return glm::dot(across, across) <= radiusSquared + 1.0e-6f * glm::dot(offset, offset);
}

glm::vec3 triangleWeights(const ShearedRay& ray, const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    const ShearedTriangle s = shearTriangle(ray, p0, p1, p2);
    const float inverse = 1.0f / (s.u + s.v + s.w);
    return {s.u * inverse, s.v * inverse, s.w * inverse};
}

}  // namespace facetray::volume
