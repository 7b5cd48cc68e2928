#include <gtest/gtest.h>

#include "lines/density.h"
#include "lines/noise_compositing.h"

namespace facetray::lines {
namespace {

TEST(NoiseCompositing, WeightsFollowEquation313) {
    // d = 2, n = 3, m = 5. A''_2 = 0.5 - 1.8 + 0.9 = -0.4 falls in w_1 (j = 1..d).
    const auto w1 = compositingWeights({0.9f, 0.9f, 0.5f, 0.1f, 0.1f}, {3, 2});
    EXPECT_NEAR(w1[0], 0.4f, 1e-6f);
    EXPECT_EQ(w1[1] + w1[2], 0.0f);
    // A''_4 = 0.2 - 2 + 1 = -0.8 falls in w_n (j = n+d-1 .. m = 4..5).
    const auto w = compositingWeights({1.0f, 1.0f, 1.0f, 1.0f, 0.2f}, {3, 2});
    EXPECT_FLOAT_EQ(w[2], 0.8f);
    EXPECT_EQ(w[0] + w[1], 0.0f);
    // A''_3 = 0.1 - 1.6 + 0.8 = -0.7 is w_2's alone (i + d - 1 = 3).
    const auto w2 = compositingWeights({0.8f, 0.8f, 0.8f, 0.1f, 0.1f, 0.1f}, {3, 2});
    EXPECT_NEAR(w2[1], 0.7f, 1e-6f);
    EXPECT_NEAR(w2[0], 0.0f, 1e-6f);
    EXPECT_EQ(compositingWeights({0.3f}, {1, 5}), (std::vector<float>{1.0f}));
}

TEST(NoiseCompositing, IsotropicRegionsAreWhiteAndUniformOnesUseTheFinestNoise) {
    FloatImage A1(2, 1, 1), noise1(2, 1, 1), noise2(1, 1, 1);
    A1.values = {0.0f, 0.6f};
    noise1.values = {0.2f, 0.2f};
    noise2.values = {0.9f};
    FloatImage A2 = noise2;
    A2.values = {0.6f};
    // Pixel 0: A = 0, S = 1. Pixel 1: A constant over the levels, no weight, S = 0.4 + 0.6 * 0.2.
    const FloatImage S = compositeNoise({A1, A2}, {noise1, noise2}, {2, 1});
    EXPECT_FLOAT_EQ(S.values[0], 1.0f);
    EXPECT_FLOAT_EQ(S.values[1], 0.4f + 0.6f * 0.2f);
}

TEST(NoiseCompositing, AnisotropyDropPicksTheCoarseNoise) {
    // n = 2, d = 1: w_1 = drop(1), w_2 = drop(2..m). A falls after level 2: only w_2 is set.
    FloatImage A1(4, 4, 1), A2(2, 2, 1), A3(1, 1, 1), N1(4, 4, 1), N2(2, 2, 1);
    std::fill(A1.values.begin(), A1.values.end(), 1.0f);
    std::fill(A2.values.begin(), A2.values.end(), 1.0f);
    A3.values = {0.0f};
    std::fill(N1.values.begin(), N1.values.end(), 0.1f);
    std::fill(N2.values.begin(), N2.values.end(), 0.7f);
    const FloatImage S = compositeNoise({A1, A2, A3}, {N1, N2}, {2, 1});
    for (float v : S.values) EXPECT_FLOAT_EQ(v, 0.7f);
}

TEST(NoiseCompositing, BilinearLevelSampling) {
    FloatImage level(2, 1, 1);
    level.values = {0.0f, 1.0f};
    // A 4-pixel row over 2 texels: centres at 0.5 and 2.5 texel... pixels read 0, 0.25, 0.75, 1.
    EXPECT_FLOAT_EQ(sampleLevel(level, 4, 1, 0, 0), 0.0f);
    EXPECT_FLOAT_EQ(sampleLevel(level, 4, 1, 1, 0), 0.25f);
    EXPECT_FLOAT_EQ(sampleLevel(level, 4, 1, 2, 0), 0.75f);
    EXPECT_FLOAT_EQ(sampleLevel(level, 4, 1, 3, 0), 1.0f);
}

TEST(NoiseCompositing, ModulationFollowsEquation316) {
    FloatImage V(1, 1, 4), S(1, 1, 1);
    V.values = {0.8f, 0.4f, 0.2f, 1.0f};
    S.values = {0.5f};
    EXPECT_EQ(modulate(V, S, 0.0f).values, V.values);
    const FloatImage half = modulate(V, S, 0.5f);
    EXPECT_FLOAT_EQ(half.values[0], 0.8f * 0.75f);
    EXPECT_FLOAT_EQ(half.values[3], 1.0f);
}

TEST(Density, LinearLogAndFocusTint) {
    EXPECT_FLOAT_EQ(normalisedDensity(5.0f, 10.0f, DensityTransfer::Linear), 0.5f);
    EXPECT_FLOAT_EQ(normalisedDensity(10.0f, 10.0f, DensityTransfer::Log), 1.0f);
    EXPECT_GT(normalisedDensity(1.0f, 100.0f, DensityTransfer::Log), normalisedDensity(1.0f, 100.0f, DensityTransfer::Linear));
    EXPECT_EQ(normalisedDensity(0.0f, 100.0f, DensityTransfer::Log), 0.0f);
    FloatImage context(2, 1, 4), doiSums(2, 1, 4);
    context.values = {1, 0, 0, 4, 1, 0, 0, 2};
    doiSums.values = {0, 0, 0, 4, 2, 2, 2, 2};  // the second pixel: every line fully in the feature
    DensityParams params;
    params.transfer = DensityTransfer::Linear;
    const FloatImage image = densityImage(context, doiSums, params);
    EXPECT_EQ((std::vector<float>(image.values.begin(), image.values.begin() + 4)), (std::vector<float>{1, 1, 1, 1}));
    EXPECT_FLOAT_EQ(image.values[4], params.doiColours.feature.r * 0.5f);
}

}  // namespace
}  // namespace facetray::lines
