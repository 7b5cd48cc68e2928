// facetray: render, benchmark and inspect unstructured and polyhedral volume data.
#include <iostream>
#include <map>

#include "cli/commands.h"

int main(int argc, char** argv) {
    CLI::App app{"facetray: Vulkan volume rendering of unstructured and general polyhedral meshes"};
    app.require_subcommand(1);
    std::map<CLI::App*, facetray::cli::Command> commands;
    auto add = [&](facetray::cli::Command (*registerCommand)(CLI::App&)) {
        size_t before = app.get_subcommands({}).size();
        facetray::cli::Command run = registerCommand(app);
        commands[app.get_subcommands({})[before]] = std::move(run);
    };
    add(facetray::cli::addRenderCommand);
    add(facetray::cli::addBenchCommand);
    add(facetray::cli::addInfoCommand);
    add(facetray::cli::addExportBoundaryCommand);
    add(facetray::cli::addExportFoamCommand);
    add(facetray::cli::addViewCommand);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        for (auto& [command, run] : commands)
            if (command->parsed()) run();
    } catch (const std::exception& e) {
        // Under mpirun a rank's error has been printed once, by rank 0 (parallel/rank_agreement.h).
        if (*e.what()) std::cerr << "facetray: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
