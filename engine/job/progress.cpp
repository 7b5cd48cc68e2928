#include "job/progress.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

namespace facetray::job {

namespace {

bool quiet() {
    const char* value = std::getenv("FACETRAY_QUIET");
    return value && std::strcmp(value, "0") != 0;
}

}  // namespace

ProgressStep::ProgressStep(std::string what)
    : what_(std::move(what)), start_(std::chrono::steady_clock::now()), uncaught_(std::uncaught_exceptions()) {
    if (!quiet()) std::fprintf(stderr, "%s ...\n", what_.c_str());
}

ProgressStep::~ProgressStep() {
    if (quiet()) return;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (std::uncaught_exceptions() > uncaught_)
        std::fprintf(stderr, "%s: failed after %.2f s\n", what_.c_str(), seconds);
    else
        std::fprintf(stderr, "%s: done in %.2f s\n", what_.c_str(), seconds);
}

}  // namespace facetray::job
