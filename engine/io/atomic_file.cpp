#include "io/atomic_file.h"

#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace facetray::io {

void writeAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& temporary)>& write) {
    std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
    if (!std::filesystem::is_directory(directory))
        throw std::runtime_error(path.string() + ": the directory " + directory.string() + " does not exist");
    std::filesystem::path temporary = path;
    temporary += ".partial-" + std::to_string(::getpid());
    try {
        write(temporary);
        std::filesystem::rename(temporary, path);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw;
    }
}

}  // namespace facetray::io
