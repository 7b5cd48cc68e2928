// Writes a Mesh as an OpenFOAM case (constant/polyMesh and cell fields), ASCII or binary,
// optionally gzipped, so meshes from any source can be checked with OpenFOAM's own tools
// (checkMesh, foamFormatConvert) and read back by readOpenFoamCase.
#pragma once

#include <filesystem>

#include "mesh/mesh.h"

namespace facetray::mesh {

enum class FoamFormat { Ascii, Binary };

struct FoamWriteOptions {
    FoamFormat format = FoamFormat::Ascii;
    bool gzip = false;  // write "name.gz" files
};

// OpenFOAM's face order: internal faces first, each with owner < neighbour (flipped where
// needed), sorted by owner then neighbour; then the boundary faces patch by patch (faces in
// no patch of mesh.patches go into a last patch "defaultFaces"). Cells and points keep their
// numbers, so cell fields stay valid. Fields are not carried over.
Mesh toOpenFoamOrder(const Mesh& mesh);

// Writes caseDir/constant/polyMesh/{points,faces,owner,neighbour,boundary} and the minimal
// system/{controlDict,fvSchemes,fvSolution} OpenFOAM's utilities need; the mesh is put into
// OpenFOAM order first.
void writeOpenFoamMesh(const Mesh& mesh, const std::filesystem::path& caseDir, const FoamWriteOptions& options);

// Writes a cell field as caseDir/<time>/<name> (volScalarField or volVectorField) with
// zero-gradient boundaries on the patches of toOpenFoamOrder(mesh).
void writeOpenFoamField(const Mesh& mesh, const std::filesystem::path& caseDir, const FieldData& field,
                        const FoamWriteOptions& options);

}  // namespace facetray::mesh
