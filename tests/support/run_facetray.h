// Runs the built facetray command line (FACETRAY_BINARY) with arguments, or any command,
// capturing its exit status and its output (stdout and stderr together), for the command-line tests.
#pragma once

#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace facetray::testing {

struct CommandResult {
    int status;
    std::string output;
};

// Any shell command line, stdout and stderr together.
inline CommandResult runCommand(const std::string& commandLine) {
    std::string command = commandLine + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string output;
    std::array<char, 4096> buffer{};
    while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
    int status = pclose(pipe);
    return {WEXITSTATUS(status), output};
}

// `launcher` goes before the binary (xvfb-run for the viewer, say).
inline CommandResult runFacetray(const std::string& arguments, const std::string& launcher = "") {
    return runCommand((launcher.empty() ? "" : launcher + " ") + std::string(FACETRAY_BINARY) + " " + arguments);
}

}  // namespace facetray::testing
