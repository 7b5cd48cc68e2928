// The neighbour table of a brick of tetrahedra: what a ray walking from tetrahedron to
// tetrahedron reads, where the TSFSL array would make it follow each cell's face cycle.
// Finding a tetrahedron's four faces in the array takes a chain of dependent reads (each
// face's header names the next), which a GPU waits for at every step of the walk; the table
// gives a cell's vertices and neighbours in two reads that depend only on the cell index.
// The ray setup and a layer's first cell still use the TSFSL array (docs/tsfsl-layout.md).
//
// Per local cell c, words 8c .. 8c + 7:
//   8c + k       (k = 0..3) the cell's vertex v_k (local vertex index)
//   8c + 4 + k   what lies across the face opposite v_k: the local index of the cell behind
//                it, or kAcrossBoundaryBit | the face's reference (header address | kFlagBit)
//                where no cell of the brick lies behind it (mesh boundary or brick submesh
//                boundary)
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace facetray::mesh::tsfsl {

inline constexpr uint32_t kTetrahedronTableWords = 8;
inline constexpr uint32_t kAcrossBoundaryBit = 1u << 31;

// The table of a brick whose every cell is a tetrahedron (everyCellIsTetrahedron; cellAddress
// as PackedTsfsl holds it), empty for any other brick.
std::vector<uint32_t> tetrahedronTable(std::span<const uint32_t> words, std::span<const uint32_t> cellAddress);

// The word across the face of cell `cell` that leaves out vertex `opposite`, one of the cell's.
uint32_t acrossFace(std::span<const uint32_t> table, uint32_t cell, uint32_t opposite);

// The cell's vertex not among `face`'s three (which are the cell's): the vertex sum less theirs.
uint32_t vertexOppositeFace(std::span<const uint32_t> table, uint32_t cell, uint32_t a, uint32_t b, uint32_t c);

}  // namespace facetray::mesh::tsfsl
