#include "parallel/rank_part.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "job/unstructured_renderer.h"
#include "mesh/bricks/rank_partition.h"
#include "mesh/derived/expression.h"
#include "mesh/generators/generate.h"
#include "mesh/openfoam/openfoam_part_reader.h"
#include "mesh/openfoam/openfoam_reader.h"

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

// The part's field and DOI, from the field of the mesh the part was cut from.
job::SceneField gatherField(const job::SceneField& source, const mesh::bricks::Submesh& sub) {
    job::SceneField field;
    field.cell = gather(source.cell, sub);
    field.point = gather(source.point, sub);
    field.cellDoi = gatherDoi(source.cellDoi, sub.globalCells);
    field.pointDoi = gatherDoi(source.pointDoi, sub.globalPoints);
    return field;
}

// The cut part's mesh and bricks, once what it was cut from is let go.
void buildPart(RankPart& part, mesh::bricks::MeshPart cut, const std::string& sourceName, uint32_t rank, uint32_t maxCellsPerBrick) {
    part.partCells = cut.sub.mesh.cellCount;
    cut.sub.mesh.sourceName = sourceName + " (rank " + std::to_string(rank) + ")";
    part.bricked = mesh::bricks::buildBricks(cut.sub.mesh, maxCellsPerBrick, &cut.region);
    part.mesh = std::move(cut.sub.mesh);
}

glm::vec2 finiteValueRange(const job::SceneField& field) {
    glm::vec2 range(std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest());
    for (float v : field.cell ? field.cell->values : field.point->values)
        if (std::isfinite(v)) range = glm::vec2(std::min(range.x, v), std::max(range.y, v));
    return range;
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
    part.field = gatherField(whole.field, cut.sub);
    const std::string sourceName = whole.mesh.sourceName;
    whole = {};  // the part's bricks are built without the whole mesh held
    buildPart(part, std::move(cut), sourceName, rank, maxCellsPerBrick);
    return part;
}

std::string wholeMeshReason(const scene::Scene& scene) {
    const std::string& path = scene.data.path;
    if (mesh::isGeneratorSpec(path)) return "a generated mesh has no file to read in part";
    if (!mesh::isOpenFoamCase(path)) return path + " is read whole (only OpenFOAM cases are read in part)";
    if (!scene.doi.empty()) return "the degree of interest is evaluated over the whole mesh";
    if (mesh::derived::looksLikeExpression(scene.data.field))
        return "the field expression '" + scene.data.field + "' is evaluated over the whole mesh";
    return "";
}

ReadRankPart readRankPart(scene::Scene& scene, uint32_t rank, uint32_t ranks, uint32_t maxCellsPerBrick) {
    ReadRankPart read;
    RankPart& part = read.part;
    mesh::PartReadMemory memory;
    const std::string& path = scene.data.path;
    std::vector<uint8_t> chosen;
    {
        const mesh::FoamCellBoxes boxes = mesh::readOpenFoamCellBoxes(path, &memory);
        read.wholeBounds = boxes.points;
        part.defaultStep = job::defaultUnstructuredStep(boxes.points, boxes.cells.size());
        mesh::bricks::RankPartition partition =
            mesh::bricks::partitionForRanks(boxes.cells, mesh::bricks::kdRootBox(boxes.points), ranks);
        part.ownedCells = partition.ownedCells[rank];
        part.rankTree = std::move(partition.tree);
        chosen.assign(boxes.cells.size(), 0);
        for (uint32_t c : mesh::bricks::cellsReaching(boxes.cells, part.rankTree.leafBox(rank))) chosen[c] = 1;
    }
    // Point values interpolated from cells take every cell round a point: the part's points
    // need the cells sharing them, beyond the part.
    const bool pointValues = scene.render.sampling != scene::Sampling::Constant;
    mesh::FoamCells cells = mesh::readOpenFoamCells(path, chosen, pointValues, &memory);
    chosen = {};
    mesh::bricks::MeshPart cut = mesh::bricks::extractPart(cells.mesh, cells.chosen, part.rankTree.leafBox(rank));
    part.field = gatherField(job::loadSceneField(cells.mesh, scene), cut.sub);
    const std::string sourceName = cells.mesh.sourceName;
    cells = {};
    buildPart(part, std::move(cut), sourceName, rank, maxCellsPerBrick);
    read.fieldRange = finiteValueRange(part.field);
    read.readPeakBytes = memory.peakBytes();
    return read;
}

}  // namespace facetray::parallel
