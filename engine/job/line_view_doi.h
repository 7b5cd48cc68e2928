// The degrees of interest a line plot shows (doi_c, doi_d, doi_s per row, doi/view_doi.h):
// the scene's feature tree (its `doi` section) on the rows of the plotted table, evaluated by
// the DOI pass the volume renderer uses (job/scene_doi.h), so both views see the same DOI. On a
// mesh a criterion reads its cell field at each row's time step, a timestep brush at its own
// step for every row of the item; on a CSV or generated table it reads the column of its name.
#pragma once

#include <string>
#include <vector>

#include "gpu/context.h"
#include "lines/line_sources.h"
#include "mesh/mesh.h"
#include "scene/scene.h"

namespace facetray::job {

// Empty without a focus. `mesh` is the mesh the table was read from (null for a table
// source), `times` the time steps of its rows (meshTable). Errors (std::runtime_error) name the scene and the criterion: unknown fields, point
// data, time steps the data lacks, a view criterion the tree lacks, both `doi` and
// `lines.focus.column`.
std::vector<lines::DoiTriple> lineViewDoi(gpu::Context& context, const scene::Scene& scene, const lines::Table& table,
                                          const mesh::Mesh* mesh, const std::vector<std::string>& times);

}  // namespace facetray::job
