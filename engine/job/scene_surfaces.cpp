#include "job/scene_surfaces.h"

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
    return surfaces;
}

}  // namespace facetray::job
