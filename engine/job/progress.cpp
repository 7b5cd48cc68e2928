#include "job/progress.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <vector>

namespace facetray::job {

namespace {

std::mutex stepsMutex;
std::vector<std::string> runningSteps;

bool quiet() {
    const char* value = std::getenv("FACETRAY_QUIET");
    return value && std::strcmp(value, "0") != 0;
}

}  // namespace

std::string currentProgressStep() {
    const std::lock_guard<std::mutex> lock(stepsMutex);
    return runningSteps.empty() ? std::string() : runningSteps.back();
}

void printWarning(const std::string& message) { std::fprintf(stderr, "facetray: warning: %s\n", message.c_str()); }

ProgressStep::ProgressStep(std::string what)
    : what_(std::move(what)), start_(std::chrono::steady_clock::now()), uncaught_(std::uncaught_exceptions()) {
    {
        const std::lock_guard<std::mutex> lock(stepsMutex);
        runningSteps.push_back(what_);
    }
    if (!quiet()) std::fprintf(stderr, "%s ...\n", what_.c_str());
}

ProgressStep::~ProgressStep() {
    {
        const std::lock_guard<std::mutex> lock(stepsMutex);
        // The last step of this name: steps on two threads need not end in order.
        const auto it = std::find(runningSteps.rbegin(), runningSteps.rend(), what_);
        if (it != runningSteps.rend()) runningSteps.erase(std::next(it).base());
    }
    if (quiet()) return;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (std::uncaught_exceptions() > uncaught_)
        std::fprintf(stderr, "%s: failed after %.2f s\n", what_.c_str(), seconds);
    else
        std::fprintf(stderr, "%s: done in %.2f s\n", what_.c_str(), seconds);
}

}  // namespace facetray::job
