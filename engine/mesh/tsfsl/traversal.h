// Plain C++ traversal of a packed TSFSL array (thesis Figure 2.19): enumerate the faces of a
// cell from any of its faces, step across a face to the neighbouring cell, and read a face's
// geometry. The GPU traversal follows the same steps (docs/tsfsl-layout.md).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace facetray::mesh::tsfsl {

// A face of a cell as traversal sees it: the face's header address and whether the cell
// meant lies in front of the face (1) or behind it (0).
struct FaceRef {
    uint32_t address = 0;
    bool cellInFront = true;
    bool operator==(const FaceRef&) const = default;
};

// The next face in the cycle of the cell `current` refers to (one step of the inner loop).
FaceRef nextFaceOfCell(std::span<const uint32_t> words, FaceRef current);

// All faces of the cell `start` refers to, in cycle order, beginning with start.
// Throws std::runtime_error if the cycle does not close (a corrupt array).
std::vector<FaceRef> facesOfCell(std::span<const uint32_t> words, FaceRef start);

// The same face seen from the cell on its other side, or nothing when no cell lies behind
// the face within this array (mesh boundary or brick submesh boundary).
std::optional<FaceRef> stepAcross(std::span<const uint32_t> words, FaceRef face);

// The index of the cell `face` refers to, read after its sequence's terminator.
uint32_t cellIndexOf(std::span<const uint32_t> words, FaceRef face);

// The vertex data of the face at `address`, in its stored orientation (the normal by the
// right-hand rule points into the cell in front).
struct FaceGeometry {
    std::span<const uint32_t> ring;  // the polygon's vertex indices
    bool fan = false;                // true: triangles (centroid, ring[i], ring[i+1 mod n])
    uint32_t centroid = 0;           // vertex index of the centroid (fans only)
    float radiusSquared = 0.0f;      // bounding sphere about the centroid (fans only)
};
FaceGeometry faceGeometry(std::span<const uint32_t> words, uint32_t address);

// Whether every cell (cellAddress: the start of each cell's sequence) is a tetrahedron: four
// triangles on four distinct vertices, what the traversal's tetrahedron variant takes for granted.
bool everyCellIsTetrahedron(std::span<const uint32_t> words, std::span<const uint32_t> cellAddress);

}  // namespace facetray::mesh::tsfsl
