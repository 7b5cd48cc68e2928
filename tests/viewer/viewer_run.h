// What the viewer tests share: `facetray view` under xvfb-run, and scenes written for a test.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/image_compare.h"
#include "support/run_facetray.h"

namespace facetray::testing {

// The viewer under xvfb-run, with a 24-bit screen (its default is 8-bit).
inline CommandResult runViewer(const std::string& arguments) {
    return runFacetray("view " + arguments, std::string(FACETRAY_XVFB_RUN) + " -a -s '-screen 0 320x240x24'");
}

inline std::filesystem::path viewerOutputDir() {
    const auto dir = testOutputDir() / "viewer";
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::filesystem::path writeTestFile(const std::string& name, const nlohmann::json& content) {
    const auto path = viewerOutputDir() / name;
    std::ofstream(path) << content.dump(2);
    return path;
}

// scenes/<name> on a small generated mesh, for a quick test.
inline nlohmann::json smallScene(const std::string& name) {
    std::ifstream in(std::string(FACETRAY_SOURCE_DIR) + "/scenes/" + name);
    nlohmann::json scene = nlohmann::json::parse(in);
    scene["data"]["path"] = "gen:poly?cells=2000";
    return scene;
}

}  // namespace facetray::testing
