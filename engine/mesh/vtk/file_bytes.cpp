#include "mesh/vtk/file_bytes.h"

#include <fstream>

#include "mesh/mesh_error.h"

namespace facetray::mesh::vtk {

std::string readFileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw MeshError(path.string() + ": cannot be opened for reading");
    const std::streamsize size = in.tellg();
    std::string bytes(static_cast<size_t>(size), '\0');
    in.seekg(0);
    if (!in.read(bytes.data(), size)) throw MeshError(path.string() + ": could not be read to its end");
    return bytes;
}

}  // namespace facetray::mesh::vtk
