#include "parallel/rank_part.h"

#include <utility>

#include "mesh/bricks/rank_partition.h"

namespace facetray::parallel {

namespace {

std::vector<float> gather(const std::vector<float>& values, const std::vector<uint32_t>& indices, int components) {
    std::vector<float> out;
    out.reserve(indices.size() * components);
    for (uint32_t i : indices)
        for (int c = 0; c < components; ++c) out.push_back(values[size_t(i) * components + c]);
    return out;
}

std::optional<mesh::FieldData> gather(const std::optional<mesh::FieldData>& field, const mesh::bricks::Submesh& sub) {
    if (!field) return std::nullopt;
    const auto& indices = field->info.location == mesh::FieldLocation::Cell ? sub.globalCells : sub.globalPoints;
    return mesh::FieldData{field->info, field->time, gather(field->values, indices, field->info.components)};
}

// An empty DOI means 1 everywhere, and stays empty.
std::vector<float> gatherDoi(const std::vector<float>& doi, const std::vector<uint32_t>& indices) {
    return doi.empty() ? doi : gather(doi, indices, 1);
}

}  // namespace

RankPart cutRankPart(job::MeshScene whole, uint32_t rank, uint32_t ranks, uint32_t maxCellsPerBrick) {
    RankPart part;
    part.defaultStep = job::defaultUnstructuredStep(whole.mesh);
    mesh::bricks::MeshPart cut = [&] {
        const std::vector<mesh::Bounds> cellBoxes = mesh::bricks::cellBounds(whole.mesh);
        mesh::bricks::RankPartition partition =
            mesh::bricks::partitionForRanks(cellBoxes, mesh::bricks::kdRootBox(whole.mesh), ranks);
        part.ownedCells = partition.ownedCells[rank];
        part.rankTree = std::move(partition.tree);
        return mesh::bricks::extractPart(whole.mesh, cellBoxes, part.rankTree.leafBox(rank));
    }();
    part.partCells = cut.sub.mesh.cellCount;
    part.field.cell = gather(whole.field.cell, cut.sub);
    part.field.point = gather(whole.field.point, cut.sub);
    part.field.cellDoi = gatherDoi(whole.field.cellDoi, cut.sub.globalCells);
    part.field.pointDoi = gatherDoi(whole.field.pointDoi, cut.sub.globalPoints);
    cut.sub.mesh.sourceName = whole.mesh.sourceName + " (rank " + std::to_string(rank) + ")";
    whole = {};  // the part's bricks are built without the whole mesh held
    part.bricked = mesh::bricks::buildBricks(cut.sub.mesh, maxCellsPerBrick, &cut.region);
    part.mesh = std::move(cut.sub.mesh);
    return part;
}

}  // namespace facetray::parallel
