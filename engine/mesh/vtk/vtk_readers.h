// Readers for VTK's unstructured grids: XML .vtu (ascii, inline base64 binary, appended raw
// or base64, zlib-compressed, any header and byte order VTK writes, several pieces) and
// legacy .vtk (ASCII and BINARY, 4.2 and 5.1 cell layouts). Tetrahedra, voxels, hexahedra,
// wedges, pyramids and polyhedra; point and cell arrays of 1 or 3 components become fields
// at the single time step "0". The mesh is validated (validate.h) before it is returned;
// bad input throws MeshError naming the file, the line or index, and what is wrong.
#pragma once

#include <filesystem>

#include "mesh/mesh.h"

namespace facetray::mesh {

Mesh readVtu(const std::filesystem::path& path);
Mesh readLegacyVtk(const std::filesystem::path& path);

}  // namespace facetray::mesh
