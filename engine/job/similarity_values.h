// The values a function-similarity criterion (doi/similarity_brush.h) reads: per item the
// distance of its curve of the criterion's field over the data's time steps from the target.
// On a mesh the times are the time steps' values (a cell or point field, as stored); on a
// table (CSV, gen:filter) they are the step indices 0, 1, ... .
#pragma once

#include <string>
#include <vector>

#include "doi/feature_tree.h"
#include "lines/table.h"
#include "mesh/mesh.h"

namespace facetray::job {

// `name` is the field to read (a vector field's "_mag"); errors name `where`.
mesh::FieldData meshSimilarityDistances(const mesh::Mesh& mesh, const std::string& name, const doi::Criterion& criterion,
                                        const std::string& where);

// Per item of the table; `column` its values (row = step * items + item).
std::vector<float> tableSimilarityDistances(const lines::Table& table, const std::vector<float>& column,
                                            const doi::Criterion& criterion);

}  // namespace facetray::job
