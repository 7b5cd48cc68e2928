#include "mesh/bricks/kd_tree.h"

#include <algorithm>
#include <string>

#include "mesh/mesh_error.h"

namespace facetray::mesh::bricks {
namespace {

constexpr double kRootMargin = 1.0e-4;  // relative to the mesh's bounding-box diagonal

// The mesh bounds widened by a small margin, so that boundary faces on the mesh's bounding
// box lie strictly inside the leaf boxes: a ray leaving the mesh there is still inside its
// brick, which draws that boundary.
Bounds paddedBounds(Bounds box) {
    const glm::dvec3 margin(kRootMargin * glm::length(box.extent()));
    box.lo -= margin;
    box.hi += margin;
    return box;
}

class Builder {
public:
    Builder(const Mesh& mesh, const std::vector<Bounds>& boxes, uint32_t maxCells)
        : mesh_(mesh), boxes_(boxes), maxCells_(maxCells) {}

    KdPartition run(const std::optional<Bounds>& root) {
        std::vector<uint32_t> all(mesh_.cellCount);
        for (uint32_t c = 0; c < mesh_.cellCount; ++c) all[c] = c;
        if (!root) {
            build(kdRootBox(mesh_), all, all);
            return std::move(result_);
        }
        std::vector<uint32_t> owned;
        for (uint32_t c : all)
            if (centreInside(boxes_[c].center(), *root)) owned.push_back(c);
        build(*root, std::move(owned), std::move(all));
        return std::move(result_);
    }

private:
    // owned: cells whose centre lies in the node (each cell in exactly one leaf);
    // overlapping: cells whose box overlaps the node box (the submesh candidates).
    uint32_t build(const Bounds& box, std::vector<uint32_t> owned, std::vector<uint32_t> overlapping) {
        const uint32_t index = static_cast<uint32_t>(result_.tree.nodes.size());
        result_.tree.nodes.push_back({box});
        const CentreSpread spread = centreSpread(boxes_, owned);
        const int axis = spread.axis;
        if (overlapping.size() <= maxCells_ || spread.extent() <= 0.0) {
            makeLeaf(index, std::move(overlapping));
            return index;
        }
        const double split = medianSplit(owned, axis, spread.centres);
        std::vector<uint32_t> ownedBelow, ownedAbove;
        for (uint32_t c : owned) (boxes_[c].center()[axis] < split ? ownedBelow : ownedAbove).push_back(c);
        owned = {};
        const auto [below, above] = splitBox(box, axis, split);
        std::vector<uint32_t> overlapBelow, overlapAbove;
        for (uint32_t c : overlapping) {
            if (boxesOverlap(boxes_[c], below)) overlapBelow.push_back(c);
            if (boxesOverlap(boxes_[c], above)) overlapAbove.push_back(c);
        }
        overlapping = {};
        const uint32_t first = build(below, std::move(ownedBelow), std::move(overlapBelow));
        const uint32_t second = build(above, std::move(ownedAbove), std::move(overlapAbove));
        result_.tree.nodes[index].setSplit(axis, split, first, second);
        return index;
    }

    // The median centre, unless equal centres would leave one side empty; then the middle
    // of the centres' extent, which always separates the lowest from the highest.
    double medianSplit(std::vector<uint32_t>& owned, int axis, const Bounds& centres) const {
        auto coordinate = [&](uint32_t c) { return boxes_[c].center()[axis]; };
        auto middle = owned.begin() + owned.size() / 2;
        std::nth_element(owned.begin(), middle, owned.end(),
                         [&](uint32_t a, uint32_t b) { return coordinate(a) < coordinate(b); });
        const double median = coordinate(*middle);
        if (median > centres.lo[axis]) return median;
        return 0.5 * (centres.lo[axis] + centres.hi[axis]);
    }

    void makeLeaf(uint32_t index, std::vector<uint32_t> cells) {
        if (cells.size() > maxCells_)
            throw MeshError(mesh_.sourceName + ": a brick around cell " + std::to_string(cells.front()) +
                            " cannot be split below " + std::to_string(cells.size()) +
                            " overlapping cells; the brick limit of " + std::to_string(maxCells_) +
                            " cells is too small for this mesh.");
        std::sort(cells.begin(), cells.end());
        result_.tree.nodes[index].leaf = result_.tree.leafCount();
        result_.tree.leafNodes.push_back(index);
        result_.leafCells.push_back(std::move(cells));
    }

    const Mesh& mesh_;
    const std::vector<Bounds>& boxes_;
    uint32_t maxCells_;
    KdPartition result_;
};

template <class NearChildFirst>
std::vector<uint32_t> inOrder(const KdTree& tree, NearChildFirst nearFirst) {
    std::vector<uint32_t> order;
    std::vector<uint32_t> stack{0};
    while (!stack.empty()) {
        const KdNode& node = tree.nodes[stack.back()];
        stack.pop_back();
        if (node.axis < 0) {
            order.push_back(node.leaf);
            continue;
        }
        const bool belowFirst = nearFirst(node);
        stack.push_back(node.children[belowFirst ? 1 : 0]);
        stack.push_back(node.children[belowFirst ? 0 : 1]);
    }
    return order;
}

}  // namespace

std::vector<uint32_t> KdTree::frontToBack(const glm::dvec3& viewDirection) const {
    // Looking along +axis, the part below the split is nearer.
    return inOrder(*this, [&](const KdNode& n) { return viewDirection[n.axis] >= 0.0; });
}

std::vector<uint32_t> KdTree::frontToBackFromEye(const glm::dvec3& eye) const {
    return inOrder(*this, [&](const KdNode& n) { return eye[n.axis] < n.split; });
}

std::vector<Bounds> cellBounds(const Mesh& mesh) {
    std::vector<Bounds> boxes(mesh.cellCount);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f)
        for (const uint32_t* v = mesh.faceBegin(f); v != mesh.faceBegin(f) + mesh.faceSize(f); ++v) {
            boxes[mesh.owner[f]].extend(mesh.points[*v]);
            if (!mesh.isBoundaryFace(f)) boxes[mesh.neighbour[f]].extend(mesh.points[*v]);
        }
    return boxes;
}

Bounds kdRootBox(const Mesh& mesh) { return kdRootBox(meshBounds(mesh)); }
Bounds kdRootBox(const Bounds& meshBounds) { return paddedBounds(meshBounds); }

bool boxesOverlap(const Bounds& a, const Bounds& b) {
    for (int i = 0; i < 3; ++i)
        if (a.hi[i] <= b.lo[i] || a.lo[i] >= b.hi[i]) return false;
    return true;
}

bool centreInside(const glm::dvec3& centre, const Bounds& box) {
    for (int i = 0; i < 3; ++i)
        if (centre[i] < box.lo[i] || centre[i] >= box.hi[i]) return false;
    return true;
}

CentreSpread centreSpread(const std::vector<Bounds>& cellBoxes, const std::vector<uint32_t>& cells) {
    CentreSpread spread;
    for (uint32_t c : cells) spread.centres.extend(cellBoxes[c].center());
    if (spread.centres.empty()) return spread;
    const glm::dvec3 e = spread.centres.extent();
    spread.axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    return spread;
}

std::pair<Bounds, Bounds> splitBox(const Bounds& box, int axis, double at) {
    Bounds below = box, above = box;
    below.hi[axis] = at;
    above.lo[axis] = at;
    return {below, above};
}

KdPartition buildKdTree(const Mesh& mesh, const std::vector<Bounds>& cellBoxes, uint32_t maxCellsPerBrick,
                        const std::optional<Bounds>& root) {
    return Builder(mesh, cellBoxes, maxCellsPerBrick).run(root);
}

}  // namespace facetray::mesh::bricks
