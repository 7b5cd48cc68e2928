#include "job/scene_doi.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "job/similarity_values.h"
#include "job/unstructured_renderer.h"
#include "mesh/point_interpolation.h"
#include "volume/doi_evaluation_pass.h"

namespace facetray::job {

namespace {

// The values of one criterion's field at its time step, with its location.
mesh::FieldData criterionValues(const mesh::Mesh& mesh, const scene::Scene& scene, const doi::Criterion& criterion,
                                const std::string& where) {
    std::optional<mesh::FieldInfo> info = mesh.fields.resolve(criterion.field);
    if (!info) throw std::runtime_error(where + " names the field '" + criterion.field + "', which the data does not have");
    const std::string name = info->components == 1 ? criterion.field : criterion.field + "_mag";
    if (criterion.similarity) return meshSimilarityDistances(mesh, name, criterion, where);
    std::string time = criterion.time.empty() ? scene.data.time : criterion.time;
    if (time.empty()) time = mesh.fields.timeSteps.back();
    const std::string* step = mesh.fields.findTime(time);  // "500" also finds "5e+02", as the catalog does
    if (!step) throw std::runtime_error(where + " reads time step '" + time + "', which the data does not have");
    return mesh.fields.load(mesh, name, *step);
}

}  // namespace

void attachDoi(gpu::Context& context, const mesh::Mesh& mesh, const scene::Scene& scene, SceneField& field) {
    const doi::FeatureSet& set = scene.doi;
    if (set.empty()) return;
    const std::string source = scene.file.empty() ? std::string("the scene") : scene.file.string();
    try {
        doi::validate(set);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(source + ": doi " + e.what());
    }
    std::vector<mesh::FieldData> loaded;
    for (size_t f = 0; f < set.features.size(); ++f)
        for (size_t c = 0; c < set.features[f].criteria.size(); ++c)
            loaded.push_back(criterionValues(mesh, scene, set.features[f].criteria[c],
                                             source + ": doi.features[" + std::to_string(f) + "].criteria[" +
                                                 std::to_string(c) + "]"));
    const bool onCells = std::all_of(loaded.begin(), loaded.end(),
                                     [](const mesh::FieldData& d) { return d.info.location == mesh::FieldLocation::Cell; });
    std::vector<std::vector<float>> columns;
    for (mesh::FieldData& d : loaded) {
        if (!onCells && d.info.location == mesh::FieldLocation::Cell)
            d = mesh::cellToPoint(mesh, d, mesh::PointWeighting::CellVolume);
        columns.push_back(std::move(d.values));
    }
    mesh::FieldData doi{{"doi", onCells ? mesh::FieldLocation::Cell : mesh::FieldLocation::Point, 1}, "", {}};
    doi.values = volume::evaluateDoiOnDevice(context, set, columns);
    if (!onCells) {
        if (scene.render.sampling == scene::Sampling::Constant)
            throw std::runtime_error(source + ": constant sampling needs the DOI on cells, and a doi criterion reads point data");
        field.cell.reset();
        field.pointDoi = std::move(doi.values);
        return;
    }
    if (field.point) field.pointDoi = mesh::cellToPoint(mesh, doi, mesh::PointWeighting::CellVolume).values;
    field.cellDoi = std::move(doi.values);
}

}  // namespace facetray::job
