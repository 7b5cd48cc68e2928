#include "job/mesh_source.h"

#include <filesystem>
#include <stdexcept>

#include "mesh/generators/generate.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh/validate.h"
#include "mesh/vtk/vtk_readers.h"

namespace facetray::job {

namespace {

mesh::Mesh readMesh(const std::string& source) {
    if (mesh::isGeneratorSpec(source)) return mesh::generateMesh(source);
    const std::filesystem::path path(source);
    if (!std::filesystem::exists(path)) throw std::runtime_error(source + ": no such file or directory");
    if (std::filesystem::is_directory(path)) {
        if (!std::filesystem::is_directory(path / "constant" / "polyMesh"))
            throw std::runtime_error(source + ": a directory, but not an OpenFOAM case (no constant/polyMesh)");
        return mesh::readOpenFoamCase(path);
    }
    if (path.extension() == ".foam" && std::filesystem::is_directory(path.parent_path() / "constant" / "polyMesh"))
        return mesh::readOpenFoamCase(path.parent_path());  // ParaView's marker file names the case
    if (path.extension() == ".vtu") return mesh::readVtu(path);
    if (path.extension() == ".vtk") return mesh::readLegacyVtk(path);
    throw std::runtime_error(source + ": unknown mesh format (expected an OpenFOAM case directory, .vtu, .vtk or gen:NAME)");
}

}  // namespace

mesh::Mesh loadMesh(const std::string& source) {
    mesh::Mesh mesh = readMesh(source);
    // The file readers validate what they read; generated meshes are checked here.
    if (mesh::isGeneratorSpec(source)) mesh::validateMesh(mesh);
    return mesh;
}

}  // namespace facetray::job
