// Which standard shape a cell has, judged by its topology alone (face count, face sizes,
// how faces share vertices), as checkMesh does, so a warped hexahedron is still a hex.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "mesh/mesh.h"

namespace facetray::mesh {

enum class CellType : uint8_t { Tet, Pyramid, Prism, Hex, Polyhedron };
inline constexpr size_t kCellTypeCount = 5;

// "tet", "pyramid", "prism", "hex", "polyhedron" (the keys of `info --json`'s cell_types).
std::string_view cellTypeName(CellType type);

// The cell's shape; cellFaces must be CellFaces::build(mesh).
CellType classifyCell(const Mesh& mesh, const CellFaces& cellFaces, uint32_t cell);

// How many cells of each type, indexed by CellType.
std::array<uint64_t, kCellTypeCount> countCellTypes(const Mesh& mesh);

uint32_t maxFacesPerCell(const Mesh& mesh);
uint32_t maxVerticesPerFace(const Mesh& mesh);

}  // namespace facetray::mesh
