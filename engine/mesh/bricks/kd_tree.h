// The kD-tree that cuts a mesh into bricks (thesis §2.3.1.1, §2.4.2.1). Leaves are bricks;
// a brick's submesh is every cell whose bounding box overlaps the leaf box (cells are not
// clipped). Splits are at the median cell centre along the longest axis of the node's cell
// centres, until every leaf's submesh holds at most maxCellsPerBrick cells.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace facetray::mesh::bricks {

struct KdNode {
    Bounds box;
    int axis = -1;       // -1 for a leaf
    double split = 0.0;  // children[0] holds coordinates below split on axis
    uint32_t children[2] = {0, 0};
    uint32_t leaf = 0;  // leaf index (brick) when axis == -1

    // An inner node: cut at `at` on `axis`, with the nodes below and above the cut.
    void setSplit(int splitAxis, double at, uint32_t below, uint32_t above) {
        axis = splitAxis;
        split = at;
        children[0] = below;
        children[1] = above;
    }
};

struct KdTree {
    std::vector<KdNode> nodes;        // nodes[0] is the root
    std::vector<uint32_t> leafNodes;  // leaf index -> node index

    uint32_t leafCount() const { return static_cast<uint32_t>(leafNodes.size()); }
    const Bounds& leafBox(uint32_t leaf) const { return nodes[leafNodes[leaf]].box; }

    // Leaves in front-to-back order for an orthographic view looking along viewDirection.
    std::vector<uint32_t> frontToBack(const glm::dvec3& viewDirection) const;
    // Leaves in front-to-back order seen from a perspective eye point.
    std::vector<uint32_t> frontToBackFromEye(const glm::dvec3& eye) const;
};

// Bounding box of every cell, from its faces' vertices.
std::vector<Bounds> cellBounds(const Mesh& mesh);

// The root box of a mesh's tree: its bounds with a small margin, so that faces on the bounds
// lie strictly inside a leaf box.
Bounds kdRootBox(const Mesh& mesh);
// The same from the bounds of the mesh's points (meshBounds), where the mesh is not held.
Bounds kdRootBox(const Bounds& meshBounds);

// Open boxes overlap (touching is not overlapping): the rule that puts a cell in a submesh.
bool boxesOverlap(const Bounds& a, const Bounds& b);

// A cell centre lies in a node box when lo <= c < hi on every axis: the rule of the splits.
bool centreInside(const glm::dvec3& centre, const Bounds& box);

// The bounds of the cells' centres and the axis along which they spread most (the axis a
// node splits; 0 for no cells or no spread).
struct CentreSpread {
    Bounds centres;
    int axis = 0;
    double extent() const { return centres.empty() ? 0.0 : centres.extent()[axis]; }
};
CentreSpread centreSpread(const std::vector<Bounds>& cellBoxes, const std::vector<uint32_t>& cells);

// A node box cut at `at` on `axis`: the part below, then the part above.
std::pair<Bounds, Bounds> splitBox(const Bounds& box, int axis, double at);

struct KdPartition {
    KdTree tree;
    std::vector<std::vector<uint32_t>> leafCells;  // per leaf: its submesh cells, increasing
};

// Throws MeshError when maxCellsPerBrick is too small for a single cell's neighbourhood.
// root: the box the leaves tile (default kdRootBox(mesh)). Where the mesh is a part of a
// larger one (parallel/), its cells centred outside root reach in from a neighbouring part:
// they join the leaves they overlap but place no split.
KdPartition buildKdTree(const Mesh& mesh, const std::vector<Bounds>& cellBoxes, uint32_t maxCellsPerBrick,
                        const std::optional<Bounds>& root = std::nullopt);

}  // namespace facetray::mesh::bricks
