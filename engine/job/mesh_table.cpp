#include "job/mesh_table.h"

#include <algorithm>
#include <stdexcept>

namespace facetray::job {

lines::Table meshTable(const mesh::Mesh& mesh, const std::string& source, const std::vector<std::string>& columns,
                       const std::vector<std::string>& times) {
    const mesh::FieldCatalog& fields = mesh.fields;
    if (fields.timeSteps.empty()) throw std::runtime_error(source + ": the mesh has no time steps to plot");
    const std::vector<std::string>& steps = times.empty() ? fields.timeSteps : times;
    lines::Table table;
    table.source = source;
    table.items = mesh.cellCount;
    table.steps = steps.size();
    table.rows = table.items * table.steps;
    for (const std::string& name : columns) {
        if (std::find(table.names.begin(), table.names.end(), name) != table.names.end()) continue;
        const std::optional<mesh::FieldInfo> info = fields.resolve(name);
        if (!info) throw std::runtime_error(source + ": no field '" + name + "' to plot");
        if (info->components != 1)
            throw std::runtime_error(source + ": field '" + name + "' is a vector; plot '" + name + "_mag' or a component");
        if (info->location != mesh::FieldLocation::Cell)
            throw std::runtime_error(source + ": field '" + name + "' is point data; a line plot of a mesh draws its cells");
        std::vector<float> column;
        column.reserve(table.rows);
        for (const std::string& time : steps) {
            const mesh::FieldData data = fields.load(mesh, name, time);
            column.insert(column.end(), data.values.begin(), data.values.end());
        }
        table.names.push_back(name);
        table.columns.push_back(std::move(column));
    }
    return table;
}

}  // namespace facetray::job
