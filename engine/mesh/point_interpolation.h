// Cell-to-point interpolation, as ParaView's "Cell Data to Point Data": each point takes a
// weighted mean of the cells that use it, so the smooth sampling modes can run on
// cell-centred solver output; and the way back, a cell's mean of its points.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/fields.h"
#include "mesh/mesh.h"

namespace facetray::mesh {

enum class PointWeighting {
    Average,          // every cell using the point counts the same (ParaView's default)
    CellVolume,       // weighted by cell volume
    InverseDistance,  // weighted by 1 / |point - cell centroid|
};

// The weights for one mesh, built once and applied to any number of cell fields (one per
// time step, say).
class CellToPointInterpolator {
public:
    CellToPointInterpolator(const Mesh& mesh, PointWeighting weighting);

    // A point field with the cell field's name and components; points no cell uses get 0.
    FieldData apply(const FieldData& cellField) const;

private:
    // Point p takes cells cells_[offsets_[p] .. offsets_[p + 1]) with weights that sum to 1.
    std::vector<uint32_t> offsets_;
    std::vector<uint32_t> cells_;
    std::vector<float> weights_;
    uint32_t cellCount_ = 0;
};

FieldData cellToPoint(const Mesh& mesh, const FieldData& cellField, PointWeighting weighting);

// For each point, the distinct cells that use it (compressed rows: offsets has points + 1).
void buildPointCells(const Mesh& mesh, std::vector<uint32_t>& offsets, std::vector<uint32_t>& cells);

// Per cell, the mean of a scalar point field over the cell's distinct points (what constant
// sampling and the splat overview show of point data).
std::vector<float> pointToCellMean(const Mesh& mesh, std::span<const float> pointValues);

}  // namespace facetray::mesh
