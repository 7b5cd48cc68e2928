// The face-based grid model every reader produces and every algorithm reads.
//
// Topology follows OpenFOAM's polyMesh convention because it is already face based:
// faces are vertex lists, each face has an owner cell and (unless it lies on the mesh
// boundary) a neighbour cell, and the right-hand-rule normal of a face points out of
// its owner into its neighbour. Standard cell types (tet, pyramid, prism, hex) are
// expressed the same way, so nothing downstream special-cases them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/fields.h"

namespace facetray::mesh {

inline constexpr int32_t kNoCell = -1;

// A named group of consecutive boundary faces (OpenFOAM's patches: faces start .. start + size).
struct BoundaryPatch {
    std::string name;
    std::string type;  // "wall", "patch", "empty", ... as the source says
    uint32_t start = 0;
    uint32_t size = 0;
};

struct Mesh {
    std::vector<glm::dvec3> points;

    // Face f has vertices faceVertices[faceOffsets[f] .. faceOffsets[f + 1]).
    std::vector<uint32_t> faceOffsets{0};
    std::vector<uint32_t> faceVertices;

    std::vector<int32_t> owner;      // per face: the cell the normal points out of
    std::vector<int32_t> neighbour;  // per face: the cell the normal points into, or kNoCell

    uint32_t cellCount = 0;

    // Boundary patches where the source names them (OpenFOAM); empty otherwise.
    std::vector<BoundaryPatch> patches;

    // Where the mesh came from, for error messages ("case/constant/polyMesh/faces").
    std::string sourceName;

    // Named cell and point fields over time steps, loaded on demand.
    FieldCatalog fields;

    uint32_t faceCount() const { return static_cast<uint32_t>(owner.size()); }
    uint32_t faceSize(uint32_t f) const { return faceOffsets[f + 1] - faceOffsets[f]; }
    const uint32_t* faceBegin(uint32_t f) const { return faceVertices.data() + faceOffsets[f]; }
    bool isBoundaryFace(uint32_t f) const { return neighbour[f] == kNoCell; }

    void addFace(const uint32_t* vertices, uint32_t count, int32_t ownerCell, int32_t neighbourCell) {
        faceVertices.insert(faceVertices.end(), vertices, vertices + count);
        faceOffsets.push_back(static_cast<uint32_t>(faceVertices.size()));
        owner.push_back(ownerCell);
        neighbour.push_back(neighbourCell);
    }
};

// Cell-to-face lists (compressed rows), derived from owner/neighbour.
struct CellFaces {
    std::vector<uint32_t> offsets;  // cellCount + 1
    std::vector<uint32_t> faces;

    static CellFaces build(const Mesh& mesh);
    uint32_t count(uint32_t cell) const { return offsets[cell + 1] - offsets[cell]; }
};

struct Bounds {
    glm::dvec3 lo{1e300};
    glm::dvec3 hi{-1e300};
    void extend(const glm::dvec3& p);
    bool empty() const { return lo.x > hi.x; }
    glm::dvec3 center() const { return 0.5 * (lo + hi); }
    glm::dvec3 extent() const { return hi - lo; }
};

Bounds meshBounds(const Mesh& mesh);

}  // namespace facetray::mesh
