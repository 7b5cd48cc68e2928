// Context geometry from glTF files (.gltf or .glb, through tinygltf): every triangle of the
// default scene's meshes in world space (node transforms applied), with its material's base
// colour, for compositing with the volume (volume/surface_layers.h).
#pragma once

#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

namespace facetray::io {

struct GltfTriangles {
    std::vector<glm::vec3> positions;  // three per triangle
    std::vector<glm::vec4> colors;     // per triangle: the material's base colour factor (white without one)
    size_t triangleCount() const { return colors.size(); }
};

// Triangles, triangle strips and fans are read; points and lines are left out. Throws
// std::runtime_error naming the file (and the mesh and primitive) when it cannot be read or
// holds data out of range.
GltfTriangles importGltfTriangles(const std::filesystem::path& path);

}  // namespace facetray::io
