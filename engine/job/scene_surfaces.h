// The surfaces a scene adds to the volume of a mesh: its slice planes, cut exactly through
// the cells (mesh/slice.h) and coloured by the scene's field, and its glTF context geometry.
#pragma once

#include "job/unstructured_renderer.h"
#include "mesh/mesh.h"
#include "scene/scene.h"
#include "volume/surface_layers.h"

namespace facetray::job {

// Slices take the field's cell values where it has them (each cell's polygon in its own
// colour, as the data is), its point values otherwise.
volume::SurfaceMesh sceneSurfaces(const mesh::Mesh& mesh, const scene::Scene& scene, const SceneField& field);

}  // namespace facetray::job
