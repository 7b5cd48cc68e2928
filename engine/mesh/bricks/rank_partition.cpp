#include "mesh/bricks/rank_partition.h"

#include <algorithm>

namespace facetray::mesh::bricks {
namespace {

class RankSplitter {
public:
    RankSplitter(const std::vector<Bounds>& boxes, uint32_t ranks) : boxes_(boxes) {
        result_.tree.leafNodes.resize(ranks);
        result_.ownedCells.resize(ranks);
    }

    RankPartition run(const Bounds& root) {
        std::vector<uint32_t> owned;
        for (uint32_t c = 0; c < boxes_.size(); ++c)
            if (centreInside(boxes_[c].center(), root)) owned.push_back(c);
        split(root, std::move(owned), 0, result_.tree.leafCount());
        return std::move(result_);
    }

private:
    uint32_t split(const Bounds& box, std::vector<uint32_t> owned, uint32_t firstRank, uint32_t ranks) {
        const uint32_t index = static_cast<uint32_t>(result_.tree.nodes.size());
        result_.tree.nodes.push_back({box});
        if (ranks == 1) {
            result_.tree.nodes[index].leaf = firstRank;
            result_.tree.leafNodes[firstRank] = index;
            result_.ownedCells[firstRank] = owned.size();
            return index;
        }
        const CentreSpread spread = centreSpread(boxes_, owned);
        const int axis = spread.axis;
        const uint32_t ranksBelow = ranks / 2;
        const double at = quantileSplit(owned, axis, spread.centres, box, double(ranksBelow) / ranks);
        std::vector<uint32_t> below, above;
        for (uint32_t c : owned) (boxes_[c].center()[axis] < at ? below : above).push_back(c);
        owned = {};
        const auto [belowBox, aboveBox] = splitBox(box, axis, at);
        const uint32_t first = split(belowBox, std::move(below), firstRank, ranksBelow);
        const uint32_t second = split(aboveBox, std::move(above), firstRank + ranksBelow, ranks - ranksBelow);
        result_.tree.nodes[index].setSplit(axis, at, first, second);
        return index;
    }

    // The centre coordinate below which `fraction` of the cells lie; where equal centres make
    // that empty, the middle of the centres (or of the box, with no spread of centres at all).
    double quantileSplit(std::vector<uint32_t>& owned, int axis, const Bounds& centres, const Bounds& box,
                         double fraction) const {
        auto coordinate = [&](uint32_t c) { return boxes_[c].center()[axis]; };
        if (!owned.empty()) {
            auto at = owned.begin() + static_cast<ptrdiff_t>(fraction * double(owned.size()));
            std::nth_element(owned.begin(), at, owned.end(),
                             [&](uint32_t a, uint32_t b) { return coordinate(a) < coordinate(b); });
            if (at != owned.end() && coordinate(*at) > centres.lo[axis]) return coordinate(*at);
            if (centres.hi[axis] > centres.lo[axis]) return 0.5 * (centres.lo[axis] + centres.hi[axis]);
        }
        return 0.5 * (box.lo[axis] + box.hi[axis]);
    }

    const std::vector<Bounds>& boxes_;
    RankPartition result_;
};

}  // namespace

RankPartition partitionForRanks(const std::vector<Bounds>& cellBoxes, const Bounds& root, uint32_t ranks) {
    return RankSplitter(cellBoxes, std::max(ranks, 1u)).run(root);
}

std::vector<uint32_t> cellsReaching(const std::vector<Bounds>& cellBoxes, const Bounds& box) {
    std::vector<uint32_t> cells;
    for (uint32_t c = 0; c < cellBoxes.size(); ++c)
        if (boxesOverlap(cellBoxes[c], box)) cells.push_back(c);
    return cells;
}

MeshPart extractPart(const Mesh& mesh, const std::vector<Bounds>& cellBoxes, const Bounds& box) {
    return extractPart(mesh, cellsReaching(cellBoxes, box), box);
}

MeshPart extractPart(const Mesh& mesh, std::span<const uint32_t> cells, const Bounds& box) {
    MeshPart part;
    part.sub = extractSubmesh(mesh, CellFaces::build(mesh), cells);
    part.region.box = box;
    part.region.onMeshBoundary.reserve(part.sub.globalFaces.size());
    for (uint32_t f : part.sub.globalFaces) part.region.onMeshBoundary.push_back(mesh.isBoundaryFace(f));
    return part;
}

}  // namespace facetray::mesh::bricks
