// The top of the kD tree when K processes render one mesh (docs/architecture.md, "Rendering
// with MPI"): K subtrees of balanced cost, one per rank, each a box that its rank's own
// bricks tile. Each split cuts the longest axis of its cells' centres at the quantile that
// gives each side cells in proportion to the ranks it gets, so any K balances, not only
// powers of two. The cost of a rank is the number of cells centred in its box.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/bricks/kd_tree.h"
#include "mesh/bricks/submesh.h"
#include "mesh/mesh.h"

namespace facetray::mesh::bricks {

struct RankPartition {
    KdTree tree;                      // one leaf per rank: leaf r is rank r's box
    std::vector<uint64_t> ownedCells; // per rank: the cells centred in its box
};

// cellBoxes: every mesh cell's box; root: the box of the whole tree (kdRootBox).
RankPartition partitionForRanks(const std::vector<Bounds>& cellBoxes, const Bounds& root, uint32_t ranks);

// A rank's part: every cell whose box overlaps the rank's box (the rule of a brick's submesh,
// so the part holds every brick of its box whole), as a standalone mesh, and the region its
// bricks tile.
struct MeshPart {
    Submesh sub;
    PartRegion region;
};

MeshPart extractPart(const Mesh& mesh, const std::vector<Bounds>& cellBoxes, const Bounds& box);
// The part of the given cells (increasing): those reaching `box` (cellsReaching), of a mesh
// that may hold more cells than the part (openfoam_part_reader.h reads them so).
MeshPart extractPart(const Mesh& mesh, std::span<const uint32_t> cells, const Bounds& box);

// The cells of a rank's part: every cell whose box overlaps the rank's box, increasing.
std::vector<uint32_t> cellsReaching(const std::vector<Bounds>& cellBoxes, const Bounds& box);

}  // namespace facetray::mesh::bricks
