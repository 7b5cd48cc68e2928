// One rank's part of a mesh scene (docs/architecture.md, "Rendering with MPI"): the top of
// the kD tree (K subtrees of balanced cost, mesh/bricks/rank_partition.h), and of the
// rank's subtree the bricks and the field values, everything else of the mesh let go.
// Plain C++: it needs no MPI, so tests cut and render parts in one process.
#pragma once

#include <cstdint>

#include "job/mesh_scene.h"
#include "mesh/bricks/bricked_mesh.h"
#include "mesh/bricks/kd_tree.h"

namespace facetray::parallel {

struct RankPart {
    mesh::bricks::KdTree rankTree;  // one leaf per rank: leaf r is rank r's box
    uint64_t ownedCells = 0;        // cells centred in this rank's box (its cost)
    uint64_t partCells = 0;         // cells the part holds: owned, and those reaching in
    mesh::Mesh mesh;                // the part: its cells, faces and points
    mesh::bricks::BrickedMesh bricked;
    job::SceneField field;          // part-local cell and point order
    float defaultStep = 0.0f;       // of the whole mesh, so every part samples alike
};

// Consumes `whole` (its arrays are freed as soon as the part is cut).
RankPart cutRankPart(job::MeshScene whole, uint32_t rank, uint32_t ranks, uint32_t maxCellsPerBrick);

}  // namespace facetray::parallel
