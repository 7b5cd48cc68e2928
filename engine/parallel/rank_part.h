// One rank's part of a mesh scene (docs/architecture.md, "Rendering with MPI"): the top of
// the kD tree (K subtrees of balanced cost, mesh/bricks/rank_partition.h), and of the
// rank's subtree the bricks and the field values, everything else of the mesh let go.
// An OpenFOAM case is read in part (readRankPart: the rank never holds the whole mesh);
// other meshes are loaded whole and cut (cutRankPart). Both give the same part.
// Plain C++: it needs no MPI, so tests cut, read and render parts in one process.
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "job/mesh_scene.h"
#include "mesh/bricks/bricked_mesh.h"
#include "mesh/bricks/kd_tree.h"
#include "scene/scene.h"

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

// Why the scene's mesh is loaded whole on every rank and then cut, or "" where readRankPart
// reads it in part: a generated mesh has no file to read in part, .vtu and .vtk files are read
// whole, and a degree of interest or a field expression (gradients, lambda2) is evaluated
// over the cells' neighbours across the parts.
std::string wholeMeshReason(const scene::Scene& scene);

struct ReadRankPart {
    RankPart part;
    mesh::Bounds wholeBounds;  // of every point of the case: what the scene is framed by
    // The finite range of the part's field (its cell values, else its point values), empty
    // (x > y) where it has none: the ranks' ranges combined are the whole field's range.
    glm::vec2 fieldRange{0.0f};
    uint64_t readPeakBytes = 0;  // mesh::PartReadMemory of the read
};

// Reads the part of the scene's OpenFOAM case (wholeMeshReason(scene) == ""), and its field
// at the scene's time step; leaves the scene's camera and transfer range to the caller
// (job::fitSceneToData with wholeBounds and the combined fieldRange).
ReadRankPart readRankPart(scene::Scene& scene, uint32_t rank, uint32_t ranks, uint32_t maxCellsPerBrick);

}  // namespace facetray::parallel
