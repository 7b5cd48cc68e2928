// The post-processing of the binned time series (§3.3.2.2): shading of the height fields,
// the four-level colour, LIC along the direction field, and their product (eq. 3.3).
#include <cmath>

#include <gtest/gtest.h>

#include "lines/binned_time_series.h"

namespace facetray::lines {
namespace {

// Every pixel holds `count` lines running along +x, with DOIs (c, d, s) from `doiAt`.
template <typename DoiAt>
std::pair<FloatImage, FloatImage> field(uint32_t w, uint32_t h, DoiAt&& doiAt) {
    FloatImage sums(w, h, 4), directions(w, h, 8);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const float count = 10.0f;
            const glm::vec3 doi = doiAt(x, y);
            float* s = sums.at(x, y);
            s[0] = count * doi.x, s[1] = count * doi.y, s[2] = count * doi.z, s[3] = count;
            float* d = directions.at(x, y);
            const float levels[4] = {count, count * doi.x, count * doi.y, count * doi.z};
            for (int k = 0; k < 4; ++k) d[2 * k] = levels[k], d[2 * k + 1] = 0.0f;
        }
    return {sums, directions};
}

float meanDifference(const FloatImage& image, int dx, int dy) {
    double sum = 0.0;
    size_t n = 0;
    for (uint32_t y = 0; y + dy < image.height; ++y)
        for (uint32_t x = 0; x + dx < image.width; ++x, ++n) sum += std::abs(image.at(x + dx, y + dy)[0] - image.at(x, y)[0]);
    return float(sum / double(n));
}

TEST(BinnedTimeSeries, LicStreaksRunAlongTheLines) {
    const auto [sums, directions] = field(64, 64, [](uint32_t, uint32_t) { return glm::vec3(0.0f); });
    BinnedSeriesParams params;
    params.ws = 0.0f, params.wc = 0.0f, params.wl = 1.0f;  // the LIC image alone
    params.lowFrequency = 1;                                // white noise only
    const FloatImage lic = binnedSeriesImage(sums, directions, DensityParams{}, params);
    EXPECT_LT(meanDifference(lic, 1, 0), 0.5f * meanDifference(lic, 0, 1));
    EXPECT_GT(meanDifference(lic, 0, 1), 0.05f);  // not washed out
}

TEST(BinnedTimeSeries, SelectedLinesGetFinerNoise) {
    // The upper half fully selected (lambda 1: pixel noise), the lower half not (4-pixel cells).
    const auto [sums, directions] = field(64, 64, [](uint32_t, uint32_t y) { return glm::vec3(y < 32 ? 1.0f : 0.0f); });
    BinnedSeriesParams params;
    params.ws = 0.0f, params.wc = 0.0f, params.wl = 1.0f, params.licSteps = 0;  // the noise itself
    const FloatImage noise = binnedSeriesImage(sums, directions, DensityParams{}, params);
    auto rowChanges = [&](uint32_t y0, uint32_t y1) {
        size_t changes = 0;
        for (uint32_t y = y0; y < y1; ++y)
            for (uint32_t x = 0; x + 1 < 64; ++x) changes += noise.at(x, y)[0] != noise.at(x + 1, y)[0];
        return changes;
    };
    EXPECT_GT(rowChanges(0, 32), 2 * rowChanges(32, 64));
}

TEST(BinnedTimeSeries, ShadingDarkensEdgesAndColourFollowsTheLevels) {
    // The feature (doi 1) in the left half: its height field steps down at x = 32.
    const auto [sums, directions] = field(64, 16, [](uint32_t x, uint32_t) { return glm::vec3(x < 32 ? 1.0f : 0.0f); });
    BinnedSeriesParams shadingOnly;
    shadingOnly.ws = 1.0f, shadingOnly.wc = 0.0f, shadingOnly.wl = 0.0f;
    const FloatImage shading = binnedSeriesImage(sums, directions, DensityParams{}, shadingOnly);
    EXPECT_FLOAT_EQ(shading.at(10, 8)[0], 1.0f);  // flat
    EXPECT_LT(shading.at(32, 8)[0], 0.9f);         // the edge, lit from the left, faces away
    BinnedSeriesParams colourOnly;
    colourOnly.ws = 0.0f, colourOnly.wc = 1.0f, colourOnly.wl = 0.0f;
    const DensityParams density;
    const FloatImage colour = binnedSeriesImage(sums, directions, density, colourOnly);
    EXPECT_NEAR(colour.at(10, 8)[0], density.doiColours.feature.r, 1e-6f);  // red, full density
    EXPECT_NEAR(colour.at(50, 8)[1], 1.0f, 1e-6f);                           // white context
    // Weights of 0 leave the product at 1 (eq. 3.3).
    BinnedSeriesParams none;
    none.ws = none.wc = none.wl = 0.0f;
    EXPECT_FLOAT_EQ(binnedSeriesImage(sums, directions, density, none).at(40, 3)[2], 1.0f);
}

}  // namespace
}  // namespace facetray::lines
