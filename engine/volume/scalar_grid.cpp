#include "volume/scalar_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace facetray::volume {

glm::vec2 ScalarGrid::valueRange() const {
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return lo == values.end() ? glm::vec2(0.0f) : glm::vec2(*lo, *hi);
}

void ScalarGrid::validate(const std::string& source) const {
    for (int a = 0; a < 3; ++a) {
        if (dims[a] < 2)
            throw VolumeError(source + ": axis " + std::to_string(a) + " has " +
                              std::to_string(dims[a]) + " samples, at least 2 are needed");
        if (!(std::isfinite(spacing[a]) && spacing[a] > 0.0f))
            throw VolumeError(source + ": axis " + std::to_string(a) + " has spacing " +
                              std::to_string(spacing[a]) + ", it must be positive");
    }
    if (values.size() != sampleCount())
        throw VolumeError(source + ": " + std::to_string(values.size()) + " values for " +
                          std::to_string(sampleCount()) + " grid samples");
    const auto bad = std::find_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); });
    if (bad != values.end()) {
        const size_t n = size_t(bad - values.begin());
        throw VolumeError(source + ": sample " + std::to_string(n % dims.x) + "," +
                          std::to_string(n / dims.x % dims.y) + "," +
                          std::to_string(n / (size_t(dims.x) * dims.y)) + " is not finite");
    }
}

}  // namespace facetray::volume
