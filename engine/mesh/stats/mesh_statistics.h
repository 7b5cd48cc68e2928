// The numbers `facetray info --json` prints (DESIGN.md): counts, cell types, the thesis'
// tetrahedron equivalent (§2.4.3.2) and the memory of the bricked TSFSL representation.
#pragma once

#include <array>
#include <cstdint>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/cell_types.h"
#include "mesh/mesh.h"

namespace facetray::mesh::stats {

struct MeshStatistics {
    uint64_t cells = 0;
    uint64_t faces = 0;
    uint64_t boundaryFaces = 0;
    uint64_t points = 0;
    std::array<uint64_t, kCellTypeCount> cellTypes{};  // indexed by CellType; names by cellTypeName
    uint32_t maxFacesPerCell = 0;
    uint32_t maxVerticesPerFace = 0;
    uint64_t tetEquivalent = 0;
    uint32_t bricks = 0;
    uint64_t cellsInBricks = 0;  // submesh sizes summed: cells near brick walls count more than once
    uint64_t tsfslBytes = 0;     // every brick's words, vertices (centroids included) and boundary list
    // The neighbour tables of bricks of tetrahedra (tsfsl/tetrahedron_table.h), which the
    // device holds beside their TSFSL arrays; not in tsfslBytes.
    uint64_t tetrahedronTableBytes = 0;
    double bytesPerCell = 0.0;
    double bytesPerTetEquivalent = 0.0;
};

// Triangles of the face as the renderer splits it: 1 for a triangle, 2 for a quad, n for an
// n-gon fanned around its centroid.
uint32_t faceTriangles(uint32_t vertexCount);

// §2.4.3.2: each triangle of an interior face gives two tetrahedra (one to the centre of each
// cell), of a boundary face one.
uint64_t tetEquivalent(const Mesh& mesh);

MeshStatistics computeStatistics(const Mesh& mesh, const bricks::BrickedMesh& bricked);

}  // namespace facetray::mesh::stats
