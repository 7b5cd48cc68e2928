// Progress of long steps (reading a mesh, building bricks), one line each on stderr, so a
// user waiting on a million-cell case sees what is happening. Silenced by FACETRAY_QUIET=1
// (currentProgressStep still follows them).
#pragma once

#include <chrono>
#include <string>

namespace facetray::job {

// The innermost step running now, on any thread ("" when none): what a window shows while
// it waits for a renderer.
std::string currentProgressStep();

// One line on stderr, "facetray: warning: <message>", even where FACETRAY_QUIET silences
// the steps: something the user should know about the result.
void printWarning(const std::string& message);

class ProgressStep {
public:
    explicit ProgressStep(std::string what);  // prints "what ..."
    ~ProgressStep();                          // prints "what: done in N s" (or "failed")
    ProgressStep(const ProgressStep&) = delete;
    ProgressStep& operator=(const ProgressStep&) = delete;

private:
    std::string what_;
    std::chrono::steady_clock::time_point start_;
    int uncaught_;
};

}  // namespace facetray::job
