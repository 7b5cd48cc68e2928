#include "mesh/bricks/bricked_mesh.h"

#include <algorithm>
#include <string>

#include "mesh/bricks/submesh.h"
#include "mesh/cell_types.h"
#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/traversal.h"

namespace facetray::mesh::bricks {
namespace {

bool onMeshBoundary(const Mesh& mesh, const PartRegion* part, uint32_t face) {
    return part ? part->onMeshBoundary[face] : mesh.isBoundaryFace(face);
}

Brick makeBrick(const Mesh& mesh, const CellFaces& cellFaces, const std::vector<Bounds>& cellBoxes, const Bounds& box,
                const std::vector<uint32_t>& cells, uint32_t brickIndex, const PartRegion* part) {
    Submesh sub = extractSubmesh(mesh, cellFaces, cells);
    sub.mesh.sourceName = mesh.sourceName + " (brick " + std::to_string(brickIndex) + ")";
    Brick brick;
    brick.box = box;
    for (uint32_t c : cells) {
        brick.maxCellDiameter = std::max(brick.maxCellDiameter, glm::length(cellBoxes[c].extent()));
        brick.cellBounds.extend(cellBoxes[c].lo);
        brick.cellBounds.extend(cellBoxes[c].hi);
    }
    brick.tsfsl = tsfsl::buildTsfsl(sub.mesh);
    brick.tetrahedra = tsfsl::everyCellIsTetrahedron(brick.tsfsl.words, brick.tsfsl.cellAddress);
    for (uint32_t f = 0; f < sub.mesh.faceCount(); ++f) {
        if (!sub.mesh.isBoundaryFace(f)) continue;
        // Face sequence generation turns every boundary face toward its one cell, so a ray
        // entering there starts in front of it.
        brick.boundaryFaces.push_back(
            tsfsl::encodeBoundaryEntry(brick.tsfsl.faceAddress[f], true, onMeshBoundary(mesh, part, sub.globalFaces[f])));
    }
    brick.globalCells = std::move(sub.globalCells);
    brick.globalPoints = std::move(sub.globalPoints);
    brick.globalFaces = std::move(sub.globalFaces);
    return brick;
}

}  // namespace

uint32_t automaticMaxCellsPerBrick(const Mesh& mesh, const CellFaces& cellFaces) {
    for (uint32_t c = 0; c < mesh.cellCount; ++c)
        if (classifyCell(mesh, cellFaces, c) != CellType::Tet) return kDefaultMaxCellsPerBrick;
    return kTetrahedralMaxCellsPerBrick;
}

size_t BrickedMesh::deviceBytes() const {
    size_t bytes = 0;
    for (const Brick& b : bricks) bytes += b.deviceBytes();
    return bytes;
}

uint64_t BrickedMesh::cellsStored() const {
    uint64_t cells = 0;
    for (const Brick& b : bricks) cells += b.globalCells.size();
    return cells;
}

BrickedMesh buildBricks(const Mesh& mesh, uint32_t maxCellsPerBrick, const PartRegion* part) {
    BrickedMesh result;
    const std::vector<Bounds> cellBoxes = cellBounds(mesh);
    const CellFaces cellFaces = CellFaces::build(mesh);
    if (maxCellsPerBrick == kAutomaticCellsPerBrick) maxCellsPerBrick = automaticMaxCellsPerBrick(mesh, cellFaces);
    KdPartition partition =
        buildKdTree(mesh, cellBoxes, maxCellsPerBrick, part ? std::optional<Bounds>(part->box) : std::nullopt);
    result.tree = std::move(partition.tree);
    for (uint32_t leaf = 0; leaf < result.tree.leafCount(); ++leaf) {
        result.bricks.push_back(
            makeBrick(mesh, cellFaces, cellBoxes, result.tree.leafBox(leaf), partition.leafCells[leaf], leaf, part));
        partition.leafCells[leaf] = {};
    }
    return result;
}

}  // namespace facetray::mesh::bricks
