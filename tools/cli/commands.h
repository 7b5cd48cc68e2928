// The verbs of the facetray command line; each registers its options on the app and
// returns the function that runs it.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "job/renderer.h"

namespace facetray::cli {

using Command = std::function<void()>;

Command addRenderCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addInfoCommand(CLI::App& app);
Command addExportBoundaryCommand(CLI::App& app);
Command addExportFoamCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);

// --data, --field, --time and --size, shared by render, bench and view.
void addSceneOverrideOptions(CLI::App& command, job::SceneOverrides& overrides);

// Loads the scene and applies the overrides; errors name the file and key.
scene::Scene loadSceneWithOverrides(const std::string& path, const job::SceneOverrides& overrides);

// Writes a JSON document atomically.
void writeJsonFile(const std::string& path, const nlohmann::json& document);

}  // namespace facetray::cli
