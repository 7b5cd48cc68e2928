// Shared helpers for the mesh tests: data paths, scratch folders, small files, and a check
// that an expression throws MeshError whose message holds given fragments.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace facetray::mesh::testing {

std::filesystem::path hotRoomDual();
// An empty folder FACETRAY_TEST_OUTPUT_DIR/mesh/<name>, cleared first.
std::filesystem::path scratchFolder(const std::string& name);
void writeText(const std::filesystem::path& path, const std::string& text);
std::string readText(const std::filesystem::path& path);
// Copies caseDir/constant/polyMesh (not the time folders) to a new case folder.
void copyPolyMesh(const std::filesystem::path& from, const std::filesystem::path& to);

// The MeshError message of fn(), or a failure if it throws nothing or something else.
std::string errorOf(const std::function<void()>& fn);

// Two meshes have identical topology and (to `tolerance`) identical points.
void expectSameMesh(const Mesh& a, const Mesh& b, double tolerance = 0.0);

}  // namespace facetray::mesh::testing
