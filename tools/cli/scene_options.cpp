#include <fstream>

#include "cli/commands.h"
#include "io/atomic_file.h"

namespace facetray::cli {

void addSceneOverrideOptions(CLI::App& command, job::SceneOverrides& overrides) {
    command.add_option_function<std::string>("--data", [&](const std::string& v) { overrides.data = v; },
                                             "Render this mesh or volume instead (camera re-framed, transfer range refit)");
    command.add_option_function<std::string>("--field", [&](const std::string& v) { overrides.field = v; },
                                             "Field to render (transfer range refit to it)");
    command.add_option_function<std::string>("--time", [&](const std::string& v) { overrides.time = v; },
                                             "Time step to render");
    command.add_option_function<std::string>(
        "--size",
        [&](const std::string& v) {
            unsigned w = 0, h = 0;
            char x = 0;
            if (std::sscanf(v.c_str(), "%u%c%u", &w, &x, &h) != 3 || x != 'x' || w < 1 || h < 1 || w > 16384 || h > 16384)
                throw CLI::ValidationError("--size", "must be WIDTHxHEIGHT, for example 512x512");
            overrides.width = w;
            overrides.height = h;
        },
        "Image size WxH (default: the scene's)");
    command.add_option_function<double>(
        "--gpu-budget",
        [&](double mib) {
            if (!(mib >= 0.0 && mib <= 1048576.0))
                throw CLI::ValidationError("--gpu-budget", "must be a number of MiB from 0 (no budget) to 1048576");
            overrides.gpuBudgetMib = mib;
        },
        "Device memory for mesh bricks in MiB; bricks beyond it are resampled (default: the scene's "
        "render.gpu_budget_mib, 0: no budget)");
}

scene::Scene loadSceneWithOverrides(const std::string& path, const job::SceneOverrides& overrides) {
    scene::Scene scene = scene::loadScene(path);
    job::applyOverrides(scene, overrides);
    return scene;
}

void writeJsonFile(const std::string& path, const nlohmann::json& document) {
    io::writeAtomically(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary);
        out << document.dump(2) << "\n";
        if (!out) throw std::runtime_error(path + ": cannot write the file");
    });
}

}  // namespace facetray::cli
