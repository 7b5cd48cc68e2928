// Writes a file through a temporary beside it and a rename, so an interrupted render
// never leaves a half-written image or report where the user expects a whole one.
#pragma once

#include <filesystem>
#include <functional>

namespace facetray::io {

// Calls write(temporaryPath); on success renames it to `path`, on failure removes it and rethrows.
void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& temporary)>& write);

}  // namespace facetray::io
