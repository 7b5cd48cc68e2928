// A mesh scene's data as makeRenderer loads it: the mesh, the field the scene asks for (with
// its degree of interest), and the scene fitted to them (camera framing, transfer range).
// The parallel renderer (parallel/) starts from it to cut the mesh into per-rank parts.
#pragma once

#include "job/unstructured_renderer.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace facetray::gpu {
class Context;
}

namespace facetray::job {

struct MeshScene {
    mesh::Mesh mesh;
    SceneField field;
};

// scene.data.path must name a mesh (not a regular volume, not a line plot).
MeshScene loadMeshScene(gpu::Context& context, scene::Scene& scene);

// The scalar the scene asks for: its cell values where it is cell data (constant sampling,
// and sub-pixel bricks), and point values (interpolated from cells if need be) for the smooth
// sampling modes.
SceneField loadSceneField(const mesh::Mesh& mesh, scene::Scene& scene);

// Camera and transfer range the scene left open are taken from the data; a constant field
// (constantFieldWarning) is warned of.
void fitSceneToData(scene::Scene& scene, const glm::vec3& boundsMin, const glm::vec3& boundsMax, glm::vec2 range);

// What to tell the user where the scene leaves the transfer range open and the field's
// values span `range` with a single value: every sample then maps to the transfer function's
// first entry, often transparent. Empty otherwise.
std::string constantFieldWarning(const scene::Scene& scene, glm::vec2 range);

}  // namespace facetray::job
