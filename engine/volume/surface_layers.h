// Surfaces composited with the volume in visibility order: slice polygons and context
// geometry as triangles, peeled into depth layers (the nearest surface per pixel, then the
// nearest behind it, ...). The volume renders once per gap between layers, limited to that
// ray interval, and each layer is composited where the rays reach it, so a semi-transparent
// surface inside the mesh shows the volume both before and behind it. This is the plain C++
// reference; surface_pass.h runs the same mathematics on the GPU.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "volume/march_params.h"
#include "volume/reference_marcher.h"

namespace facetray::volume {

// How a triangle is coloured: from the transfer function at its interpolated value (slices),
// or in a fixed colour; optionally shaded by a headlight. Colours are not premultiplied.
struct SurfaceMaterial {
    glm::vec4 color{1.0f};  // rgb: fixed colour; a: opacity (also of value-coloured surfaces)
    glm::uvec4 flags{0u};   // x: colour by value, y: shaded
};
static_assert(sizeof(SurfaceMaterial) == 32);

struct SurfaceMesh {
    std::vector<glm::vec4> vertices;      // three per triangle: xyz position, w value
    std::vector<uint32_t> materialOf;     // per triangle, an index into materials
    std::vector<SurfaceMaterial> materials;
    size_t triangleCount() const { return materialOf.size(); }
    bool empty() const { return materialOf.empty(); }
    bool opaque() const;  // every material has opacity 1
};

inline constexpr uint32_t kNoSurface = 0xffffffffu;
inline constexpr float kNoSurfaceDepth = std::numeric_limits<float>::infinity();

// Ray-triangle intersection (Möller and Trumbore) in the operation order of surface.glsl:
// true with the ray parameter t and barycentrics (u, v) of vertices 1 and 2 on a hit.
bool intersectSurfaceTriangle(const scene::Ray& ray, const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                              float& t, float& u, float& v);

// Whether a hit at t lies behind the previous layer's depth (0 for the first layer), by
// more than the margin that keeps a surface from being peeled twice.
bool behindLayer(float t, float previousDepth);

// The premultiplied colour of triangle `triangle` where the ray hits it at (u, v).
glm::vec4 shadeSurface(const SurfaceMesh& surfaces, uint32_t triangle, const scene::Ray& ray, float u, float v,
                       const MarchFrame& frame, std::span<const glm::vec4> table);

struct SurfaceLayer {
    std::vector<glm::vec4> color;  // premultiplied, per pixel (0 where no surface)
    std::vector<float> depth;      // ray parameter, kNoSurfaceDepth where no surface
};

// Up to `maxLayers` layers, front to back; stops early once a layer is empty.
std::vector<SurfaceLayer> renderSurfaceLayersReference(const SurfaceMesh& surfaces, const MarchFrame& frame,
                                                       std::span<const glm::vec4> table, uint32_t maxLayers);

// Per pixel the ray interval (near, far) the volume renders before layer `index` is
// composited: from the previous layer's depth (0 for the first) to this layer's (infinity
// past the last).
std::vector<glm::vec2> rayIntervals(std::span<const SurfaceLayer> layers, size_t index, size_t pixels);

// Composites a layer behind what the accumulation image holds (front to back).
void compositeSurfaceLayer(AccumulationImage& accumulation, const SurfaceLayer& layer);

}  // namespace facetray::volume
