// Reading one part of an OpenFOAM case, so that a rank of `mpirun -np K facetray render`
// never holds the whole mesh (docs/architecture.md, "Rendering with MPI"). The faces, owner
// and neighbour files are streamed side by side, face by face, several times:
//   readOpenFoamCellBoxes: every cell's bounding box (what bricks::cellBounds gives for the
//     whole mesh, so the ranks' partition is the one of a single process), keeping no face;
//   readOpenFoamCells: the faces of the chosen cells only (counted in one pass, kept in the
//     next; with point neighbours, two passes before find every cell that shares a point with
//     them), their points, and a field loader that keeps the values of those cells only.
// The files are parsed by the same cursor as the whole-case reader (foam_input.h,
// face_stream.h), with the same errors.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "mesh/mesh.h"

namespace facetray::mesh {

// The most bytes a part read held at one time, counted array by array: in the pass of the
// cell boxes (every point and one box per cell: the floor of a rank's memory, whatever K),
// and in the passes of the part (flags per point and cell, the kept mesh and its maps). The
// files' read windows (about 1 MiB each, three at a time) come on top.
struct PartReadMemory {
    uint64_t cellBoxBytes = 0;
    uint64_t partBytes = 0;
    uint64_t peakBytes() const { return std::max(cellBoxBytes, partBytes); }
    void notePart(uint64_t heldBytes) { partBytes = std::max(partBytes, heldBytes); }
};

struct FoamCellBoxes {
    std::vector<Bounds> cells;  // per case cell, from its faces' points
    Bounds points;              // of every point (meshBounds of the whole mesh)
};

FoamCellBoxes readOpenFoamCellBoxes(const std::filesystem::path& caseDir, PartReadMemory* memory = nullptr);

// The kept cells as a mesh: the kept cells in case order, then one "outside" cell standing
// for every cell not kept (so that each kept face keeps its case orientation, owner and
// neighbour: geometry and cell-to-point weights come out exactly as on the whole mesh); the
// faces of kept cells in case order; their points in case order. Its field catalog is the
// case's, loading the kept cells' values (the outside cell reads 0). A face has neighbour
// kNoCell exactly where it lies on the case's boundary.
struct FoamCells {
    Mesh mesh;
    std::vector<uint32_t> cells;   // kept cell -> case cell (without the outside cell)
    std::vector<uint32_t> points;  // kept point -> case point
    std::vector<uint32_t> chosen;  // the chosen cells, as kept cells
};

// chosen: one flag per case cell. pointNeighbours: keep also every cell sharing a point with
// a chosen cell, so that cell-to-point interpolation at the chosen cells' points sees every
// cell around them.
FoamCells readOpenFoamCells(const std::filesystem::path& caseDir, const std::vector<uint8_t>& chosen, bool pointNeighbours,
                            PartReadMemory* memory = nullptr);

}  // namespace facetray::mesh
