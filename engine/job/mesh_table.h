// The cell fields of a mesh over its time steps as a line-plot table: every cell an item, one
// row per (time step, cell) (row = step * cells + cell), one column per field a plot names
// (stored or derived scalars such as "U_mag"). Fields are read one (field, time) at a time.
#pragma once

#include <string>
#include <vector>

#include "lines/table.h"
#include "mesh/mesh.h"

namespace facetray::job {

// The rows of the time steps `times` (all of the mesh's when empty), in their order.
// Errors name the source and the field: unknown names, point fields (a line plot of a mesh
// draws its cells), and fields missing at a time step.
lines::Table meshTable(const mesh::Mesh& mesh, const std::string& source, const std::vector<std::string>& columns,
                       const std::vector<std::string>& times = {});

}  // namespace facetray::job
