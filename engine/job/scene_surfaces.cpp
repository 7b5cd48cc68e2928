#include "job/scene_surfaces.h"

#include <map>
#include <tuple>

#include "io/gltf_import.h"
#include "mesh/slice.h"

namespace facetray::job {

volume::SurfaceMesh sceneSurfaces(const mesh::Mesh& mesh, const scene::Scene& scene, const SceneField& field) {
    volume::SurfaceMesh surfaces;
    const mesh::FieldData& data = field.cell ? *field.cell : *field.point;
    for (const scene::SliceSpec& spec : scene.slices) {
        const mesh::SliceGeometry slice = mesh::sliceMesh(mesh, {spec.origin, spec.normal}, data.values, data.info.location);
        const uint32_t material = uint32_t(surfaces.materials.size());
        surfaces.materials.push_back({glm::vec4(1.0f, 1.0f, 1.0f, spec.opacity), glm::uvec4(1u, 0u, 0u, 0u)});
        for (size_t i = 0; i < slice.positions.size(); ++i)
            surfaces.vertices.emplace_back(slice.positions[i], slice.values[i]);
        surfaces.materialOf.insert(surfaces.materialOf.end(), slice.triangleCount(), material);
    }
    for (const scene::ContextGeometry& geometry : scene.context) {
        const io::GltfTriangles triangles = io::importGltfTriangles(geometry.path);
        // One material per distinct colour of this file.
        std::map<std::tuple<float, float, float, float>, uint32_t> materials;
        for (size_t t = 0; t < triangles.triangleCount(); ++t) {
            glm::vec4 color = triangles.colors[t];
            if (geometry.color) color = glm::vec4(*geometry.color, color.a);
            if (geometry.opacity) color.a = *geometry.opacity;
            const auto key = std::make_tuple(color.r, color.g, color.b, color.a);
            auto [found, added] = materials.try_emplace(key, uint32_t(surfaces.materials.size()));
            if (added) surfaces.materials.push_back({color, glm::uvec4(0u, geometry.shaded ? 1u : 0u, 0u, 0u)});
            surfaces.materialOf.push_back(found->second);
            for (int k = 0; k < 3; ++k) surfaces.vertices.emplace_back(triangles.positions[3 * t + k], 0.0f);
        }
    }
    return surfaces;
}

}  // namespace facetray::job
