#include "job/plot_data.h"

#include <optional>
#include <stdexcept>

#include "job/line_view_doi.h"
#include "job/mesh_source.h"
#include "job/mesh_table.h"
#include "job/progress.h"
#include "lines/table_source.h"

namespace facetray::job {


PlotData loadPlotData(gpu::Context& context, const scene::Scene& scene) {
    const scene::LinePlotSpec& spec = *scene.lines;
    std::optional<mesh::Mesh> mesh;
    std::vector<std::string> times;
    PlotData data;
    if (lines::isTableSource(scene.data.path)) {
        if (spec.renderedStepOnly)
            throw std::runtime_error(scene.data.path + ": lines.time_steps \"rendered\" needs a mesh's time steps");
        ProgressStep step("reading table " + scene.data.path);
        data.table = lines::loadTable(scene.data.path);
    } else {
        {
            ProgressStep step("reading mesh " + scene.data.path);
            mesh = loadMesh(scene.data.path);
        }
        times = mesh->fields.timeSteps;
        if (spec.renderedStepOnly) {
            const std::string time = scene.data.time.empty() ? times.back() : scene.data.time;
            const std::string* step = mesh->fields.findTime(time);
            if (!step) throw std::runtime_error(scene.data.path + ": the data has no time step '" + time + "'");
            times = {*step};
        }
        std::vector<std::string> columns = spec.axes;
        if (!spec.focusColumn.empty()) columns.push_back(spec.focusColumn);
        ProgressStep step("reading fields over " + std::to_string(times.size()) + " time steps");
        data.table = meshTable(*mesh, scene.data.path, columns, times);
    }
    ProgressStep step("evaluating the degree of interest");
    data.doi = lineViewDoi(context, scene, data.table, mesh ? &*mesh : nullptr, times);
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
