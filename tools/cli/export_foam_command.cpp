#include <iostream>

#include "cli/commands.h"
#include "job/mesh_source.h"
#include "mesh/openfoam/openfoam_writer.h"

namespace facetray::cli {

namespace {

struct ExportFoamOptions {
    std::string mesh;
    std::string output;
    bool binary = false;
    bool gzip = false;
};

// Every cell field at every time step goes with the mesh, so the case renders as its source.
void runExportFoam(const ExportFoamOptions& options) {
    const mesh::Mesh m = job::loadMesh(options.mesh);
    const mesh::FoamWriteOptions write{options.binary ? mesh::FoamFormat::Binary : mesh::FoamFormat::Ascii, options.gzip};
    mesh::writeOpenFoamMesh(m, options.output, write);
    size_t fields = 0;
    for (const mesh::FieldInfo& field : m.fields.fields) {
        if (field.location != mesh::FieldLocation::Cell) continue;
        for (const std::string& time : m.fields.timeSteps) mesh::writeOpenFoamField(m, options.output, m.fields.load(m, field.name, time), write);
        ++fields;
    }
    std::cout << "wrote " << std::filesystem::absolute(options.output).string() << " (" << m.cellCount << " cells, " << fields
              << " cell fields at " << m.fields.timeSteps.size() << " time steps)\n";
}

}  // namespace

Command addExportFoamCommand(CLI::App& app) {
    auto options = std::make_shared<ExportFoamOptions>();
    CLI::App* command = app.add_subcommand("export-foam", "Write a mesh and its cell fields as an OpenFOAM case");
    command->add_option("mesh", options->mesh, "OpenFOAM case directory, .vtu, .vtk, or gen:NAME")->required();
    command->add_option("-o,--output", options->output, "The case directory to write")->required();
    command->add_flag("--binary", options->binary, "Binary lists (default ASCII)");
    command->add_flag("--gzip", options->gzip, "Gzip every file");
    return [options] { runExportFoam(*options); };
}

}  // namespace facetray::cli
