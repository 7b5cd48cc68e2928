#include "volume/brick_importance.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace facetray::volume {

namespace {

uint32_t binOf(float value, float lo, float hi, uint32_t bins) {
    if (!(hi > lo)) return 0;
    const float f = (value - lo) / (hi - lo);
    if (!(f > 0.0f)) return 0;  // NaN as well
    return std::min(uint32_t(f * float(bins)), bins - 1);
}

}  // namespace

float normalisedEntropy(std::span<const uint32_t> histogram) {
    double total = 0.0;
    for (uint32_t count : histogram) total += count;
    if (total == 0.0 || histogram.size() < 2) return 0.0f;
    double entropy = 0.0;
    for (uint32_t count : histogram)
        if (count > 0) {
            const double p = count / total;
            entropy -= p * std::log(p);
        }
    return float(std::clamp(entropy / std::log(double(histogram.size())), 0.0, 1.0));
}

BrickImportance brickImportance(std::span<const glm::vec2> values, glm::vec2 scalarRange, uint32_t bins) {
    if (values.empty() || bins == 0) return {};
    std::vector<uint32_t> doiHistogram(bins, 0), scalarHistogram(bins, 0);
    double doiSum = 0.0;
    for (const glm::vec2& v : values) {
        const float doi = std::clamp(v.y, 0.0f, 1.0f);
        doiSum += doi;
        ++doiHistogram[binOf(doi, 0.0f, 1.0f, bins)];
        ++scalarHistogram[binOf(v.x, scalarRange.x, scalarRange.y, bins)];
    }
    return {float(doiSum / double(values.size())), normalisedEntropy(doiHistogram), normalisedEntropy(scalarHistogram)};
}

}  // namespace facetray::volume
