#include <iomanip>
#include <iostream>

#include "cli/commands.h"
#include "job/mesh_source.h"
#include "job/progress.h"
#include "mesh/bricks/bricked_mesh.h"
#include "mesh/derived/expression.h"
#include "mesh/stats/mesh_statistics.h"

namespace facetray::cli {

namespace {

struct InfoOptions {
    std::string mesh;
    bool json = false;
    uint32_t maxCellsPerBrick = mesh::bricks::kAutomaticCellsPerBrick;
};

nlohmann::json statisticsJson(const mesh::Mesh& m, const mesh::stats::MeshStatistics& s) {
    nlohmann::json types = nlohmann::json::object();
    for (size_t t = 0; t < mesh::kCellTypeCount; ++t)
        types[std::string(mesh::cellTypeName(mesh::CellType(t)))] = s.cellTypes[t];
    // Stored fields, then examples of what may be derived from them (docs/derived-fields.md).
    nlohmann::json fields = nlohmann::json::array();
    auto describe = [&](const std::vector<mesh::FieldInfo>& list, bool derived) {
        for (const auto& f : list)
            fields.push_back({{"name", f.name},
                              {"location", f.location == mesh::FieldLocation::Cell ? "cell" : "point"},
                              {"components", f.components},
                              {"derived", derived}});
    };
    describe(m.fields.fields, false);
    describe(mesh::derived::offeredDerivedFields(m.fields), true);
    return {{"source", m.sourceName},
            {"cells", s.cells},
            {"faces", s.faces},
            {"boundary_faces", s.boundaryFaces},
            {"points", s.points},
            {"cell_types", types},
            {"max_faces_per_cell", s.maxFacesPerCell},
            {"max_vertices_per_face", s.maxVerticesPerFace},
            {"tet_equivalent", s.tetEquivalent},
            {"bricks", s.bricks},
            {"cells_in_bricks", s.cellsInBricks},
            {"tsfsl_bytes", s.tsfslBytes},
            {"tetrahedron_table_bytes", s.tetrahedronTableBytes},
            {"bytes_per_cell", s.bytesPerCell},
            {"bytes_per_tet_equivalent", s.bytesPerTetEquivalent},
            {"fields", fields},
            {"time_steps", m.fields.timeSteps}};
}

void runInfo(const InfoOptions& options) {
    mesh::Mesh m = [&] {
        job::ProgressStep step("reading mesh " + options.mesh);
        return job::loadMesh(options.mesh);
    }();
    mesh::bricks::BrickedMesh bricked = [&] {
        job::ProgressStep step("building bricks and TSFSL");
        return mesh::bricks::buildBricks(m, options.maxCellsPerBrick);
    }();
    nlohmann::json info = statisticsJson(m, mesh::stats::computeStatistics(m, bricked));
    if (options.json) {
        std::cout << info.dump(2) << "\n";
        return;
    }
    std::cout << info["source"].get<std::string>() << "\n";
    for (const char* key : {"cells", "faces", "boundary_faces", "points", "max_faces_per_cell", "max_vertices_per_face",
                            "tet_equivalent", "bricks", "tsfsl_bytes", "tetrahedron_table_bytes", "bytes_per_cell",
                            "bytes_per_tet_equivalent"})
        std::cout << "  " << std::left << std::setw(26) << key << info[key] << "\n";
    std::cout << "  cell_types                 " << info["cell_types"].dump() << "\n";
    for (bool derived : {false, true}) {
        std::cout << (derived ? "\n  derived fields, e.g.      " : "  fields                    ");
        for (const auto& f : info["fields"])
            if (f["derived"].get<bool>() == derived) std::cout << " " << f["name"].get<std::string>();
    }
    std::cout << "\n  time_steps                 " << info["time_steps"].size() << "\n";
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
    auto options = std::make_shared<InfoOptions>();
    CLI::App* info = app.add_subcommand("info", "Describe a mesh: counts, cell types, fields, TSFSL memory");
    info->add_option("mesh", options->mesh, "OpenFOAM case directory, .vtu, .vtk, or gen:NAME[?key=value&...]")->required();
    info->add_flag("--json", options->json, "Print JSON (the keys DESIGN.md lists)");
    info->add_option("--max-cells-per-brick", options->maxCellsPerBrick,
                     "kD-tree brick size limit (default: 65536 cells, 262144 in a mesh of tetrahedra only)")
        ->check(CLI::Range(scene::kMinCellsPerBrick, scene::kMaxCellsPerBrick));
    return [options] { runInfo(*options); };
}

}  // namespace facetray::cli
