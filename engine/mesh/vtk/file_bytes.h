#pragma once

#include <filesystem>
#include <string>

namespace facetray::mesh::vtk {

// The whole file; throws MeshError naming it if it cannot be opened or read.
std::string readFileBytes(const std::filesystem::path& path);

}  // namespace facetray::mesh::vtk
