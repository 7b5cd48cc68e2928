// A mesh cut into kD-tree bricks, each with its own packed TSFSL array over local indices,
// its vertex array, its submesh boundary faces (where rays enter) and the maps back to the
// mesh (thesis §2.4.2.1, Figure 2.17). docs/tsfsl-layout.md describes what the GPU reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/bricks/kd_tree.h"
#include "mesh/mesh.h"
#include "mesh/tsfsl/packed.h"
#include "mesh/tsfsl/tetrahedron_table.h"

namespace facetray::mesh::bricks {

// The most cells a brick owns where the caller names no limit (kAutomaticCellsPerBrick).
// The thesis keeps 64K so that 16-bit indices do (§2.3.1.1). Ours are wider; what bounds a
// brick is its array's 24-bit word addresses (mesh/tsfsl/layout.h), and within them fewer,
// larger bricks are faster: each brick costs a ray setup per depth layer and a restart of
// every ray crossing it (docs/performance.md, "Brick size"). A tetrahedron takes about 10
// words, so 262,144 of them fill a sixth of the addresses; a general polyhedron takes tens
// (gen:poly about 70), which 65,536 cells a brick keep well inside them.
inline constexpr uint32_t kDefaultMaxCellsPerBrick = 65536;
inline constexpr uint32_t kTetrahedralMaxCellsPerBrick = 262144;
inline constexpr uint32_t kAutomaticCellsPerBrick = 0;

// kTetrahedralMaxCellsPerBrick where every cell of the mesh is a tetrahedron (classifyCell),
// else kDefaultMaxCellsPerBrick; cellFaces is CellFaces::build(mesh).
uint32_t automaticMaxCellsPerBrick(const Mesh& mesh, const CellFaces& cellFaces);

struct Brick {
    Bounds box;                          // the kD-tree leaf box; cells may reach beyond it
    double maxCellDiameter = 0.0;        // largest cell bounding-box diagonal (when to sample constant, §2.4.2.3)
    Bounds cellBounds;                   // the bounds of its cells, which may reach beyond `box`
    std::vector<uint32_t> globalCells;   // local cell -> mesh cell
    std::vector<uint32_t> globalPoints;  // local vertex -> mesh point (the first pointCount vertices)
    std::vector<uint32_t> globalFaces;   // local face -> mesh face
    tsfsl::PackedTsfsl tsfsl;
    // One entry per submesh boundary face (encodeBoundaryEntry in mesh/tsfsl/layout.h): its
    // header address, the flag a ray entering through it starts with, and whether it lies on
    // the mesh boundary (otherwise its other cell belongs to another brick's submesh only).
    std::vector<uint32_t> boundaryFaces;
    // Every cell a tetrahedron (tsfsl::everyCellIsTetrahedron), found once when the brick is
    // built: the memory plan asks for tetrahedronTableBytes() at every re-plan.
    bool tetrahedra = false;

    // What the renderer keeps on the device: words, vertices and the boundary face list.
    size_t deviceBytes() const { return tsfsl.bytes() + boundaryFaces.size() * sizeof(uint32_t); }
    // The neighbour table the device holds beside them for a brick of tetrahedra
    // (tsfsl/tetrahedron_table.h), 0 for other bricks.
    uint64_t tetrahedronTableBytes() const {
        return tetrahedra ? uint64_t(tsfsl.cellAddress.size()) * tsfsl::kTetrahedronTableWords * sizeof(uint32_t) : 0;
    }
};

struct BrickedMesh {
    KdTree tree;
    std::vector<Brick> bricks;  // indexed by kD-tree leaf

    size_t deviceBytes() const;
    uint64_t cellsStored() const;  // sum of submesh sizes: cells near brick walls count twice
};

// Where the mesh is one process's part of a larger mesh (mesh/bricks/rank_partition.h): the
// box its bricks tile, and per face of the part whether it lies on the whole mesh's boundary
// (a face where the part ends inside the mesh is no boundary to draw).
struct PartRegion {
    Bounds box;
    std::vector<bool> onMeshBoundary;
};

// maxCellsPerBrick kAutomaticCellsPerBrick: automaticMaxCellsPerBrick(mesh).
BrickedMesh buildBricks(const Mesh& mesh, uint32_t maxCellsPerBrick = kAutomaticCellsPerBrick,
                        const PartRegion* part = nullptr);

}  // namespace facetray::mesh::bricks
