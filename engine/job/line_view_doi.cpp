#include "job/line_view_doi.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "job/similarity_values.h"
#include "volume/doi_evaluation_pass.h"

namespace facetray::job {

namespace {

// A per-item value in every row of a table of `steps` time steps.
std::vector<float> everyStep(const std::vector<float>& perItem, size_t steps) {
    std::vector<float> column;
    column.reserve(perItem.size() * steps);
    for (size_t s = 0; s < steps; ++s) column.insert(column.end(), perItem.begin(), perItem.end());
    return column;
}

// One criterion's value for every row of a mesh table over `times` (row = step * cells + cell).
std::vector<float> meshCriterionColumn(const mesh::Mesh& mesh, const std::vector<std::string>& times,
                                       const doi::Criterion& criterion, const std::string& where) {
    const mesh::FieldCatalog& fields = mesh.fields;
    const std::optional<mesh::FieldInfo> info = fields.resolve(criterion.field);
    if (!info) throw std::runtime_error(where + " names the field '" + criterion.field + "', which the data does not have");
    if (info->location != mesh::FieldLocation::Cell)
        throw std::runtime_error(where + " reads point data ('" + criterion.field + "'); a line plot of a mesh draws its cells");
    const std::string name = info->components == 1 ? criterion.field : criterion.field + "_mag";
    if (criterion.similarity) return everyStep(meshSimilarityDistances(mesh, name, criterion, where).values, times.size());
    std::vector<float> column;
    column.reserve(size_t(mesh.cellCount) * times.size());
    if (criterion.time.empty()) {
        for (const std::string& time : times) {
            const mesh::FieldData data = fields.load(mesh, name, time);
            column.insert(column.end(), data.values.begin(), data.values.end());
        }
        return column;
    }
    const std::string* step = fields.findTime(criterion.time);
    if (!step) throw std::runtime_error(where + " reads time step '" + criterion.time + "', which the data does not have");
    return everyStep(fields.load(mesh, name, *step).values, times.size());
}

}  // namespace

std::vector<lines::DoiTriple> lineViewDoi(gpu::Context& context, const scene::Scene& scene, const lines::Table& table,
                                          const mesh::Mesh* mesh, const std::vector<std::string>& times) {
    const scene::LinePlotSpec& spec = *scene.lines;
    const std::string source = scene.file.empty() ? std::string("the scene") : scene.file.string();
    if (scene.doi.empty()) {
        if (spec.viewCriterion) throw std::runtime_error(source + ": lines.view_criterion needs a doi section");
        return spec.focusColumn.empty() ? std::vector<lines::DoiTriple>()
                                        : lines::columnRangeDoi(table, spec.focusColumn, spec.focusRange.first, spec.focusRange.second);
    }
    if (!spec.focusColumn.empty())
        throw std::runtime_error(source + ": lines.focus.column and a doi section both define the focus; keep one");
    try {
        doi::validate(scene.doi);
        if (spec.viewCriterion) doi::validateView(scene.doi, *spec.viewCriterion);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(source + ": doi " + e.what());
    }
    std::vector<std::vector<float>> columns;
    for (size_t f = 0; f < scene.doi.features.size(); ++f)
        for (size_t c = 0; c < scene.doi.features[f].criteria.size(); ++c) {
            const doi::Criterion& criterion = scene.doi.features[f].criteria[c];
            const std::string where = source + ": doi.features[" + std::to_string(f) + "].criteria[" + std::to_string(c) + "]";
            if (mesh) {
                columns.push_back(meshCriterionColumn(*mesh, times, criterion, where));
                continue;
            }
            if (!criterion.time.empty())
                throw std::runtime_error(where + " is a timestep brush; a table (" + table.source + ") has no named time steps");
            if (std::find(table.names.begin(), table.names.end(), criterion.field) == table.names.end())
                throw std::runtime_error(where + " names the column '" + criterion.field + "', which " + table.source + " does not have");
            if (!criterion.similarity) {
                columns.push_back(table.column(criterion.field));
                continue;
            }
            if (table.steps < 2) throw std::runtime_error(where + " compares curves over time; " + table.source + " has one time step");
            columns.push_back(everyStep(tableSimilarityDistances(table, table.column(criterion.field), criterion), table.steps));
        }
    const doi::ViewDoi doi = volume::evaluateViewDoiOnDevice(context, scene.doi, columns, spec.viewCriterion);
    std::vector<lines::DoiTriple> rows(doi.set.size());
    for (size_t r = 0; r < rows.size(); ++r) rows[r] = {doi.criterion[r], doi.feature[r], doi.set[r]};
    return rows;
}

}  // namespace facetray::job
