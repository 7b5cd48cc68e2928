// What an attribute view plots: the table of its scene's data (a CSV or generated table, or a
// mesh's cell fields over its time steps) and the degrees of interest of its rows.
#pragma once

#include <vector>

#include "gpu/context.h"
#include "lines/table.h"
#include "lines/line_sources.h"
#include "scene/scene.h"

namespace facetray::job {

struct PlotData {
    lines::Table table;
    std::vector<lines::DoiTriple> doi;  // per row; empty without a focus
};

PlotData loadPlotData(gpu::Context& context, const scene::Scene& scene);

// The view a scene's `lines` section asks for.
lines::LineView lineView(const scene::LinePlotSpec& spec);

}  // namespace facetray::job
