#include "mesh/tsfsl/face_sequences.h"

#include <string>

#include "mesh/mesh_error.h"

namespace facetray::mesh::tsfsl {
namespace {

// First phase: a face faces toward the cell its normal points into. The mesh normal points
// out of the owner, so interior faces face their neighbour; boundary faces are reversed so
// that they face their only cell.
void orientByMeshNormals(const Mesh& mesh, FaceSequences& s, std::vector<uint32_t>& n) {
    const uint32_t faceCount = mesh.faceCount();
    s.frontCell.resize(faceCount);
    s.backCell.resize(faceCount);
    s.reversed.resize(faceCount);
    for (uint32_t f = 0; f < faceCount; ++f) {
        const bool boundary = mesh.isBoundaryFace(f);
        s.frontCell[f] = boundary ? mesh.owner[f] : mesh.neighbour[f];
        s.backCell[f] = boundary ? kNoCell : mesh.owner[f];
        s.reversed[f] = boundary ? 1 : 0;
        ++n[s.frontCell[f]];
    }
}

// Second phase, for one empty sequence: take the face to the neighbour with the most faces
// (among faces not yet used in this round), and keep going from that neighbour while taking
// the face emptied it.
void fillEmptySequence(const Mesh& mesh, const CellFaces& cellFaces, uint32_t emptyCell, FaceSequences& s,
                       std::vector<uint32_t>& n, std::vector<uint8_t>& used, std::vector<uint32_t>& usedFaces) {
    uint32_t current = emptyCell;
    for (;;) {
        int64_t bestFace = -1;
        uint32_t bestCount = 0;
        for (uint32_t k = cellFaces.offsets[current]; k < cellFaces.offsets[current + 1]; ++k) {
            const uint32_t f = cellFaces.faces[k];
            if (used[f] || s.backCell[f] != static_cast<int32_t>(current)) continue;
            const uint32_t neighbourCount = n[s.frontCell[f]];
            if (bestFace < 0 || neighbourCount > bestCount) {
                bestFace = f;
                bestCount = neighbourCount;
            }
        }
        if (bestFace < 0)
            throw MeshError(mesh.sourceName + ": cell " + std::to_string(current) +
                            " has no face it can take into its face sequence (is the cell closed?).");
        const uint32_t f = static_cast<uint32_t>(bestFace);
        const int32_t neighbour = s.frontCell[f];
        s.frontCell[f] = static_cast<int32_t>(current);
        s.backCell[f] = neighbour;
        s.reversed[f] ^= 1;
        ++n[current];
        --n[neighbour];
        used[f] = 1;
        usedFaces.push_back(f);
        if (n[neighbour] != 0) break;
        current = static_cast<uint32_t>(neighbour);
    }
    for (uint32_t f : usedFaces) used[f] = 0;
    usedFaces.clear();
}

}  // namespace

FaceSequences buildFaceSequences(const Mesh& mesh, const CellFaces& cellFaces) {
    FaceSequences s;
    std::vector<uint32_t> n(mesh.cellCount, 0);
    orientByMeshNormals(mesh, s, n);

    for (uint32_t count : n) s.emptyAfterFirstPhase += count == 0 ? 1 : 0;

    std::vector<uint8_t> used(mesh.faceCount(), 0);
    std::vector<uint32_t> usedFaces;
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        // Earlier rounds may already have filled this one.
        if (n[c] != 0) continue;
        fillEmptySequence(mesh, cellFaces, c, s, n, used, usedFaces);
    }

    s.offsets.assign(mesh.cellCount + 1, 0);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) s.offsets[c + 1] = s.offsets[c] + n[c];
    s.faces.resize(s.offsets.back());
    std::vector<uint32_t> cursor(s.offsets.begin(), s.offsets.end() - 1);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) s.faces[cursor[s.frontCell[f]]++] = f;
    return s;
}

}  // namespace facetray::mesh::tsfsl
