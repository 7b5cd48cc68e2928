#include "job/plot_data.h"

#include <optional>

#include "job/line_view_doi.h"
#include "job/mesh_source.h"
#include "job/mesh_table.h"
#include "job/progress.h"
#include "lines/table_source.h"

namespace facetray::job {

PlotData loadPlotData(gpu::Context& context, const scene::Scene& scene) {
    const scene::LinePlotSpec& spec = *scene.lines;
    std::optional<mesh::Mesh> mesh;
    PlotData data;
    if (lines::isTableSource(scene.data.path)) {
        ProgressStep step("reading table " + scene.data.path);
        data.table = lines::loadTable(scene.data.path);
    } else {
        {
            ProgressStep step("reading mesh " + scene.data.path);
            mesh = loadMesh(scene.data.path);
        }
        std::vector<std::string> columns = spec.axes;
        if (!spec.focusColumn.empty()) columns.push_back(spec.focusColumn);
        ProgressStep step("reading fields over " + std::to_string(mesh->fields.timeSteps.size()) + " time steps");
        data.table = meshTable(*mesh, scene.data.path, columns);
    }
    ProgressStep step("evaluating the degree of interest");
    data.doi = lineViewDoi(context, scene, data.table, mesh ? &*mesh : nullptr);
    return data;
}

lines::LineView lineView(const scene::LinePlotSpec& spec) {
    const lines::ViewKind kind = spec.view == "time_series"   ? lines::ViewKind::TimeSeries
                                 : spec.view == "phase_space" ? lines::ViewKind::PhaseSpace
                                 : spec.view == "scatterplot" ? lines::ViewKind::Scatterplot
                                 : spec.view == "histogram"   ? lines::ViewKind::Histogram
                                                              : lines::ViewKind::ParallelCoordinates;
    return {kind, spec.axes, spec.ranges};
}

}  // namespace facetray::job
