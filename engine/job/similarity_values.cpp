#include "job/similarity_values.h"

#include <cmath>
#include <stdexcept>

namespace facetray::job {

mesh::FieldData meshSimilarityDistances(const mesh::Mesh& mesh, const std::string& name, const doi::Criterion& criterion,
                                        const std::string& where) {
    const mesh::FieldCatalog& fields = mesh.fields;
    if (fields.timeSteps.size() < 2) throw std::runtime_error(where + " compares curves over time; the data has one time step");
    std::vector<float> times, column;
    mesh::FieldInfo info;
    for (const std::string& step : fields.timeSteps) {
        char* end = nullptr;
        const double t = std::strtod(step.c_str(), &end);
        if (end == step.c_str() || *end != '\0' || !std::isfinite(t))
            throw std::runtime_error(where + " compares curves over time, and time step '" + step + "' is not a number");
        times.push_back(float(t));
        mesh::FieldData data = fields.load(mesh, name, step);
        info = data.info;
        column.insert(column.end(), data.values.begin(), data.values.end());
    }
    const size_t items = column.size() / times.size();
    return {{"distance", info.location, 1}, fields.timeSteps.back(),
            doi::similarityDistances(*criterion.similarity, times, column, items)};
}

std::vector<float> tableSimilarityDistances(const lines::Table& table, const std::vector<float>& column,
                                            const doi::Criterion& criterion) {
    std::vector<float> times(table.steps);
    for (size_t s = 0; s < times.size(); ++s) times[s] = float(s);
    return doi::similarityDistances(*criterion.similarity, times, column, table.items);
}

}  // namespace facetray::job
