// OpenFOAM cases, read natively: constant/polyMesh/{points, faces, owner, neighbour,
// boundary} (ASCII or binary, faceList or faceCompactList, each optionally .gz), and the
// volScalarField / volVectorField internal fields of every numeric time directory, which
// the mesh's FieldCatalog reads only when asked.
#pragma once

#include <filesystem>

#include "mesh/mesh.h"

namespace facetray::mesh {

// caseDir is the case folder (or a file inside it such as case/case.foam). The mesh is
// validated (validate.h) before it is returned; every problem throws MeshError naming the
// file and what is wrong.
Mesh readOpenFoamCase(const std::filesystem::path& caseDir);

// Whether `path` looks like an OpenFOAM case (it, or the folder of the file it names, holds
// constant/polyMesh/faces or faces.gz).
bool isOpenFoamCase(const std::filesystem::path& path);

}  // namespace facetray::mesh
