// Meshes a scene or `facetray info` can name: an OpenFOAM case directory, a .vtu or
// legacy .vtk file, or a generator (gen:hexbox, gen:mixed, gen:poly). Every mesh is
// validated on load (by its reader, or here for generators), so later stages never see an
// open cell or an index out of range.
#pragma once

#include <string>

#include "mesh/mesh.h"

namespace facetray::job {

mesh::Mesh loadMesh(const std::string& source);

}  // namespace facetray::job
