// Face sequence generation (thesis §2.4.1.2): every face is oriented so that it faces toward
// exactly one cell (the cell in its front half-space), and every cell ends with exactly one
// non-empty face sequence, the faces facing toward it.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace facetray::mesh::tsfsl {

struct FaceSequences {
    // Per face, after orientation: the cell in front (its sequence holds the face) and the
    // cell behind (kNoCell for mesh boundary faces, which are turned to face their cell).
    std::vector<int32_t> frontCell;
    std::vector<int32_t> backCell;
    // Per face: 1 when the stored orientation is the reverse of the mesh's vertex order
    // (boundary faces, and interior faces flipped by the second phase).
    std::vector<uint8_t> reversed;

    // Cell c's sequence is faces[offsets[c] .. offsets[c + 1]), in increasing face order.
    std::vector<uint32_t> offsets;
    std::vector<uint32_t> faces;

    // Cells whose sequence was empty after the first phase (for diagnostics and tests).
    uint32_t emptyAfterFirstPhase = 0;

    uint32_t count(uint32_t cell) const { return offsets[cell + 1] - offsets[cell]; }
};

// Throws MeshError naming the cell if a cell has no face at all to take.
FaceSequences buildFaceSequences(const Mesh& mesh, const CellFaces& cellFaces);

}  // namespace facetray::mesh::tsfsl
