// Embedded SPIR-V lookup (the table is generated at build time).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace facetray::shaders {

// The SPIR-V words of a shader by its file name, e.g. "march_structured.comp".
// Throws std::runtime_error for an unknown name.
std::span<const uint32_t> spirv(std::string_view fileName);

}  // namespace facetray::shaders
