// The timing report of DESIGN.md: frame time from the host clock, and for every pass
// (by name, over all its invocations in a frame) the GPU time from timestamp queries,
// as min / median / max over the frames.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "job/renderer.h"

namespace facetray::job {

struct Stats {
    double min = 0, median = 0, max = 0;
    static Stats of(std::vector<double> values);
};

nlohmann::json timingReport(const std::string& device, uint32_t width, uint32_t height,
                            const std::vector<FrameReport>& frames, const MemoryReport& memory);

}  // namespace facetray::job
