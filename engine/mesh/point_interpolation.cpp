#include "mesh/point_interpolation.h"

#include <algorithm>
#include <string>

#include "mesh/geometry.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh {

namespace {

// Calls emit(point, cell) once for each distinct point of each cell, cells in order (a
// point shared by several faces of a cell counts once).
template <class Emit>
void forEachDistinctCellPoint(const Mesh& mesh, const CellFaces& cellFaces, Emit&& emit) {
    // lastCell marks a point already counted for the cell being visited.
    std::vector<uint32_t> lastCell(mesh.points.size(), UINT32_MAX);
    for (uint32_t c = 0; c < mesh.cellCount; ++c)
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1]; ++k) {
            const uint32_t f = cellFaces.faces[k];
            for (const uint32_t* v = mesh.faceBegin(f); v != mesh.faceBegin(f) + mesh.faceSize(f); ++v)
                if (lastCell[*v] != c) {
                    lastCell[*v] = c;
                    emit(*v, c);
                }
        }
}

}  // namespace

void buildPointCells(const Mesh& mesh, std::vector<uint32_t>& offsets, std::vector<uint32_t>& cells) {
    const CellFaces cellFaces = CellFaces::build(mesh);
    const size_t pointCount = mesh.points.size();
    offsets.assign(pointCount + 1, 0);
    forEachDistinctCellPoint(mesh, cellFaces, [&](uint32_t p, uint32_t) { ++offsets[p + 1]; });
    for (size_t p = 0; p < pointCount; ++p) offsets[p + 1] += offsets[p];
    cells.resize(offsets.back());
    std::vector<uint32_t> cursor(offsets.begin(), offsets.end() - 1);
    forEachDistinctCellPoint(mesh, cellFaces, [&](uint32_t p, uint32_t c) { cells[cursor[p]++] = c; });
}

std::vector<float> pointToCellMean(const Mesh& mesh, std::span<const float> pointValues) {
    if (pointValues.size() != mesh.points.size())
        throw MeshError(mesh.sourceName + ": " + std::to_string(pointValues.size()) + " point values for " +
                        std::to_string(mesh.points.size()) + " points");
    std::vector<double> sums(mesh.cellCount, 0.0);
    std::vector<uint32_t> counts(mesh.cellCount, 0);
    forEachDistinctCellPoint(mesh, CellFaces::build(mesh), [&](uint32_t p, uint32_t c) {
        sums[c] += pointValues[p];
        ++counts[c];
    });
    std::vector<float> means(mesh.cellCount, 0.0f);
    for (uint32_t c = 0; c < mesh.cellCount; ++c)
        if (counts[c] > 0) means[c] = float(sums[c] / counts[c]);
    return means;
}

CellToPointInterpolator::CellToPointInterpolator(const Mesh& mesh, PointWeighting weighting) : cellCount_(mesh.cellCount) {
    buildPointCells(mesh, offsets_, cells_);
    weights_.resize(cells_.size());
    CellGeometry geometry;
    if (weighting != PointWeighting::Average) geometry = computeCellGeometry(mesh);
    const double tiny = 1e-12 * std::max(1.0, glm::length(meshBounds(mesh).extent()));
    std::vector<double> raw;
    for (size_t p = 0; p + 1 < offsets_.size(); ++p) {
        raw.clear();
        double sum = 0.0;
        for (uint32_t k = offsets_[p]; k < offsets_[p + 1]; ++k) {
            const uint32_t c = cells_[k];
            double w = 1.0;
            if (weighting == PointWeighting::CellVolume) w = std::max(geometry.volumes[c], 0.0);
            if (weighting == PointWeighting::InverseDistance)
                w = 1.0 / std::max(glm::length(mesh.points[p] - geometry.centroids[c]), tiny);
            raw.push_back(w);
            sum += w;
        }
        for (size_t i = 0; i < raw.size(); ++i)
            weights_[offsets_[p] + i] = float(sum > 0.0 ? raw[i] / sum : 1.0 / double(raw.size()));
    }
}

FieldData CellToPointInterpolator::apply(const FieldData& cellField) const {
    const int n = cellField.info.components;
    if (cellField.info.location != FieldLocation::Cell || cellField.values.size() != size_t(cellCount_) * n)
        throw MeshError("field '" + cellField.info.name + "' at time " + cellField.time +
                        " is not a cell field of this mesh and cannot be interpolated to points.");
    FieldData result{cellField.info, cellField.time, {}};
    result.info.location = FieldLocation::Point;
    const size_t points = offsets_.size() - 1;
    result.values.assign(points * n, 0.0f);
    for (size_t p = 0; p < points; ++p)
        for (uint32_t k = offsets_[p]; k < offsets_[p + 1]; ++k)
            for (int i = 0; i < n; ++i) result.values[p * n + i] += weights_[k] * cellField.values[size_t(cells_[k]) * n + i];
    return result;
}

FieldData cellToPoint(const Mesh& mesh, const FieldData& cellField, PointWeighting weighting) {
    return CellToPointInterpolator(mesh, weighting).apply(cellField);
}

}  // namespace facetray::mesh
