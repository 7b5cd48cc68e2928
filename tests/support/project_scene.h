// A scene from the project's scenes/ folder, with the command line's --data and --size
// overrides applied (job::applyOverrides: another data set re-frames the camera and refits the
// range), as the renderer tests load their scenes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "job/renderer.h"
#include "scene/scene.h"

namespace facetray::testing {

inline scene::Scene projectScene(const std::string& name, const std::optional<std::string>& data, uint32_t width,
                                 uint32_t height) {
    scene::Scene s = scene::loadScene(std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes" / name);
    job::applyOverrides(s, {.data = data, .width = width, .height = height});
    return s;
}

}  // namespace facetray::testing
