// The pieces of an OpenFOAM case that the whole-case reader (openfoam_reader.h) and the part
// reader (openfoam_part_reader.h) share: the case folder, the owner note, the points, the
// cell fields of the time directories and their loader, which can keep only chosen cells.
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/openfoam/foam_input.h"

namespace facetray::mesh::openfoam {

// The case folder of a case path (the folder itself, or the folder of a file in it).
std::filesystem::path caseFolder(const std::filesystem::path& path);
// Its constant/polyMesh folder; fails naming the case when there is none.
std::filesystem::path polyMeshFolder(const std::filesystem::path& path);

// A number in the owner/neighbour header note ("nCells:10547"), if present.
std::optional<uint64_t> noteValue(const std::string& note, std::string_view key);

// Fails naming the file unless its class is one of `classes`.
void requireClass(const FoamInput& in, std::initializer_list<std::string_view> classes);

// Refuses, from the owner header's note, a mesh that cannot fit the memory limit before any
// list is read.
void requireMeshMemory(const std::filesystem::path& polyMesh);

// The cell count the owner (or neighbour) note gives, if any, must be the one owner and
// neighbour refer to.
void checkNoteCells(const std::filesystem::path& polyMesh, std::optional<uint64_t> noteCells, uint32_t cellCount);

// constant/polyMesh/points.
std::vector<glm::dvec3> readPoints(const std::filesystem::path& polyMesh);

// The internal field of a volScalarField or volVectorField file: one tuple per cell, or with
// `keep` (increasing case cells) the tuples of those cells only, the file then holding one
// tuple for each of the case's `caseCells` cells.
FieldData readInternalField(const std::filesystem::path& file, const FieldInfo& info, const std::string& time,
                            uint32_t caseCells, const std::vector<uint32_t>* keep = nullptr);

// Finds the fields of every time directory from their headers alone and installs a loader
// that reads one (field, time) file when asked: every cell of the case, or with `keep` the
// kept cells, and 0 for any further cell of the mesh it loads for (a part's outside cell).
void catalogFields(const std::filesystem::path& caseDir, Mesh& mesh, uint32_t caseCells = 0,
                   std::shared_ptr<const std::vector<uint32_t>> keep = nullptr);

}  // namespace facetray::mesh::openfoam
