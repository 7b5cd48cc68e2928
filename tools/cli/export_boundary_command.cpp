#include <iostream>

#include "cli/commands.h"
#include "io/gltf_export.h"
#include "job/mesh_source.h"

namespace facetray::cli {

namespace {

struct ExportOptions {
    std::string mesh;
    std::string output;
    std::string field;
    std::string time;
};

void runExportBoundary(const ExportOptions& options) {
    if (std::filesystem::path(options.output).extension() != ".glb")
        throw std::runtime_error(options.output + ": the boundary is written as binary glTF, name it OUT.glb");
    mesh::Mesh m = job::loadMesh(options.mesh);
    std::optional<mesh::FieldData> data;
    if (!options.field.empty()) {
        if (m.fields.timeSteps.empty()) throw std::runtime_error(options.mesh + ": the mesh has no fields");
        const std::string time = options.time.empty() ? m.fields.timeSteps.back() : options.time;
        data = m.fields.load(m, options.field, time);
        if (data->info.components != 1)
            throw std::runtime_error(options.field + " is a vector field: export " + options.field + "_mag or a component");
    }
    io::BoundaryExportSummary summary = io::exportBoundaryGlb(m, data ? &data->values : nullptr, options.output,
                                                              data ? std::optional(data->info.location) : std::nullopt);
    std::cout << "wrote " << std::filesystem::absolute(options.output).string() << " (" << summary.triangles
              << " triangles";
    if (data) std::cout << ", " << options.field << " in [" << summary.valueMin << ", " << summary.valueMax << "]";
    std::cout << ")\n";
}

}  // namespace

Command addExportBoundaryCommand(CLI::App& app) {
    auto options = std::make_shared<ExportOptions>();
    CLI::App* command = app.add_subcommand("export-boundary", "Write the mesh boundary as binary glTF (.glb)");
    command->add_option("mesh", options->mesh, "OpenFOAM case directory, .vtu, .vtk, or gen:NAME")->required();
    command->add_option("-o,--output", options->output, "Output file OUT.glb")->required();
    command->add_option("--field", options->field, "Scalar field shown as vertex colour (vectors: NAME_mag, NAME_x, ...)");
    command->add_option("--time", options->time, "Time step of the field (default: the last)");
    return [options] { runExportBoundary(*options); };
}

}  // namespace facetray::cli
