#include "volume/surface_layers.h"

#include <algorithm>
#include <cmath>

#include "scene/transfer_function.h"

namespace facetray::volume {

bool SurfaceMesh::opaque() const {
    return std::all_of(materials.begin(), materials.end(), [](const SurfaceMaterial& m) { return m.color.a >= 1.0f; });
}

bool intersectSurfaceTriangle(const scene::Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                              float& t, float& u, float& v) {
    const glm::vec3 e1 = v1 - v0, e2 = v2 - v0;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float det = glm::dot(e1, p);
    if (det == 0.0f) return false;  // seen edge-on
    const float inverse = 1.0f / det;
    const glm::vec3 s = ray.origin - v0;
    u = glm::dot(s, p) * inverse;
    if (!(u >= 0.0f && u <= 1.0f)) return false;
    const glm::vec3 q = glm::cross(s, e1);
    v = glm::dot(ray.direction, q) * inverse;
    if (!(v >= 0.0f && u + v <= 1.0f)) return false;
    t = glm::dot(e2, q) * inverse;
    return t > 0.0f;
}

bool behindLayer(float t, float previousDepth) {
    return t > previousDepth + 1e-5f * std::max(previousDepth, 1.0f);
}

glm::vec4 shadeSurface(const SurfaceMesh& surfaces, uint32_t triangle, const scene::Ray& ray, float u, float v,
                       const MarchFrame& frame, std::span<const glm::vec4> table) {
    const glm::vec4* corner = &surfaces.vertices[3 * size_t(triangle)];
    const SurfaceMaterial& material = surfaces.materials[surfaces.materialOf[triangle]];
    glm::vec3 rgb(material.color);
    if (material.flags.x != 0u) {
        const float value = (1.0f - u - v) * corner[0].w + u * corner[1].w + v * corner[2].w;
        rgb = glm::vec3(scene::lookupTransferTable(
            table, scene::windowScalar(value, frame.window_and_step.x, frame.window_and_step.y)));
    }
    if (material.flags.y != 0u) {
        const glm::vec3 n = glm::normalize(glm::cross(glm::vec3(corner[1] - corner[0]), glm::vec3(corner[2] - corner[0])));
        rgb *= 0.3f + 0.7f * std::abs(glm::dot(n, ray.direction));
    }
    const float alpha = material.color.a;
    return glm::vec4(alpha * rgb, alpha);
}

std::vector<SurfaceLayer> renderSurfaceLayersReference(const SurfaceMesh& surfaces, const MarchFrame& frame,
                                                       std::span<const glm::vec4> table, uint32_t maxLayers) {
    const uint32_t width = frame.mode_table_size.z, height = frame.mode_table_size.w;
    const size_t pixels = size_t(width) * height;
    std::vector<SurfaceLayer> layers;
    std::vector<float> previous(pixels, 0.0f);
    for (uint32_t k = 0; k < maxLayers && !surfaces.empty(); ++k) {
        SurfaceLayer layer{std::vector<glm::vec4>(pixels, glm::vec4(0.0f)), std::vector<float>(pixels, kNoSurfaceDepth)};
        bool any = false;
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x) {
                const size_t i = size_t(y) * width + x;
                const scene::Ray ray = scene::packedCameraRay(frame.camera, x, y);
                // The nearest hit behind the previous layer; of equal depths, the lowest triangle.
                uint32_t nearest = kNoSurface;
                float nearestT = kNoSurfaceDepth, nearestU = 0.0f, nearestV = 0.0f;
                for (uint32_t tri = 0; tri < surfaces.triangleCount(); ++tri) {
                    float t, u, v;
                    const glm::vec4* c = &surfaces.vertices[3 * size_t(tri)];
                    if (!intersectSurfaceTriangle(ray, glm::vec3(c[0]), glm::vec3(c[1]), glm::vec3(c[2]), t, u, v) ||
                        !behindLayer(t, previous[i]) || !(t < nearestT))
                        continue;
                    nearest = tri;
                    nearestT = t;
                    nearestU = u;
                    nearestV = v;
                }
                if (nearest == kNoSurface) continue;
                layer.depth[i] = nearestT;
                layer.color[i] = shadeSurface(surfaces, nearest, ray, nearestU, nearestV, frame, table);
                any = true;
            }
        if (!any) break;
        previous = layer.depth;
        layers.push_back(std::move(layer));
    }
    return layers;
}

std::vector<glm::vec2> rayIntervals(std::span<const SurfaceLayer> layers, size_t index, size_t pixels) {
    std::vector<glm::vec2> intervals(pixels, glm::vec2(0.0f, kNoSurfaceDepth));
    for (size_t i = 0; i < pixels; ++i) {
        if (index > 0) intervals[i].x = layers[index - 1].depth[i];
        if (index < layers.size()) intervals[i].y = layers[index].depth[i];
    }
    return intervals;
}

void compositeSurfaceLayer(AccumulationImage& accumulation, const SurfaceLayer& layer) {
    for (size_t i = 0; i < accumulation.pixels.size(); ++i) {
        glm::vec4& a = accumulation.pixels[i];
        a += (1.0f - a.a) * layer.color[i];
    }
}

}  // namespace facetray::volume
