// The "over" operator of sort-last compositing against front-to-back compositing of one ray's
// samples in one go (thesis eq. 2.8, 2.9): splitting the ray anywhere, compositing each
// stretch from zero and combining the stretches with over, in any grouping, gives the same.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "parallel/over_compositing.h"

namespace facetray::parallel {
namespace {

struct Sample {
    float r, g, b, alpha;  // straight colour and opacity
};

// Front to back: C += T alpha c, T *= 1 - alpha; the pixel is (C, 1 - T).
std::vector<float> composite(const std::vector<Sample>& samples, size_t begin, size_t end) {
    float c[3] = {0, 0, 0}, transmittance = 1.0f;
    for (size_t i = begin; i < end; ++i) {
        const Sample& s = samples[i];
        c[0] += transmittance * s.alpha * s.r;
        c[1] += transmittance * s.alpha * s.g;
        c[2] += transmittance * s.alpha * s.b;
        transmittance *= 1.0f - s.alpha;
    }
    return {c[0], c[1], c[2], 1.0f - transmittance};
}

std::vector<Sample> randomRay(std::mt19937& random, size_t count) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), opacity(0.0f, 0.3f);
    std::vector<Sample> samples(count);
    for (Sample& s : samples) s = {unit(random), unit(random), unit(random), opacity(random)};
    return samples;
}

void expectNear(const std::vector<float>& actual, const std::vector<float>& expected) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], 2e-6f) << "channel " << c;
}

TEST(OverCompositing, TwoStretchesOfARayGiveTheWholeRay) {
    std::mt19937 random(7);
    for (int trial = 0; trial < 50; ++trial) {
        const std::vector<Sample> ray = randomRay(random, 40);
        const size_t cut = std::uniform_int_distribution<size_t>(0, ray.size())(random);
        const std::vector<float> front = composite(ray, 0, cut);
        std::vector<float> back = composite(ray, cut, ray.size());
        compositeOver(front.data(), back.data(), 1);
        expectNear(back, composite(ray, 0, ray.size()));
    }
}

TEST(OverCompositing, FourStretchesCombineInAnyGroupingButOnlyInViewOrder) {
    std::mt19937 random(11);
    const std::vector<Sample> ray = randomRay(random, 64);
    std::vector<std::vector<float>> parts;
    for (size_t k = 0; k < 4; ++k) parts.push_back(composite(ray, 16 * k, 16 * (k + 1)));
    // ((0 over 1) over (2 over 3)), as a reduction tree of four ranks combines them.
    std::vector<float> left = parts[1], right = parts[3];
    compositeOver(parts[0].data(), left.data(), 1);
    compositeOver(parts[2].data(), right.data(), 1);
    compositeOver(left.data(), right.data(), 1);
    expectNear(right, composite(ray, 0, ray.size()));
    // (0 over (1 over (2 over 3))), as a chain would.
    std::vector<float> chain = parts[3];
    for (int k = 2; k >= 0; --k) compositeOver(parts[k].data(), chain.data(), 1);
    expectNear(chain, right);
    // Swapping two stretches changes the pixel: the order of the view matters.
    std::vector<float> swapped = parts[0];
    compositeOver(parts[1].data(), swapped.data(), 1);
    std::vector<float> inOrder = parts[1];
    compositeOver(parts[0].data(), inOrder.data(), 1);
    EXPECT_GT(std::abs(swapped[0] - inOrder[0]) + std::abs(swapped[1] - inOrder[1]), 1e-3f);
}

TEST(OverCompositing, AnOpaqueFrontHidesTheBackAndAnEmptyOneShowsIt) {
    const float back[4] = {0.2f, 0.3f, 0.4f, 0.5f};
    const std::vector<float> opaque = {0.6f, 0.1f, 0.0f, 1.0f}, empty = {0.0f, 0.0f, 0.0f, 0.0f};
    std::vector<float> hidden(back, back + 4), shown(back, back + 4);
    compositeOver(opaque.data(), hidden.data(), 1);
    compositeOver(empty.data(), shown.data(), 1);
    expectNear(hidden, opaque);
    expectNear(shown, std::vector<float>(back, back + 4));
}

TEST(OverCompositing, EveryPixelOfAnImageIsCombined) {
    std::vector<float> front = {0.5f, 0, 0, 0.5f, 0, 0, 0, 0}, back = {0, 0, 1, 1, 0, 1, 0, 1};
    compositeOver(front.data(), back.data(), 2);
    EXPECT_EQ(back, (std::vector<float>{0.5f, 0, 0.5f, 1, 0, 1, 0, 1}));
}

}  // namespace
}  // namespace facetray::parallel
