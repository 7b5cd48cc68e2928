// The function-similarity brush (thesis §3.3.2.3) on planted perfusion-like time-intensity
// curves: wash-in/wash-out, plateau and steady rise, with random amplitude, baseline offset
// and noise, sampled at unequal intervals. The brush for the wash-out pattern must find the
// planted wash-out curves (precision and recall) under each comparison that suits the data.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "doi/similarity_brush.h"

namespace facetray::doi {
namespace {

enum class Pattern { WashOut, Plateau, SteadyRise };

// Sample times of a perfusion scan: dense during the inflow, sparser later.
const std::vector<float> kTimes = {0, 1, 2, 3, 4, 6, 8, 11, 14, 18, 22, 26, 30};

float curve(Pattern pattern, float t) {
    const float rise = std::min(t / 3.0f, 1.0f);  // the contrast agent arrives within 3 time units
    switch (pattern) {
        case Pattern::WashOut: return t <= 3.0f ? rise : 1.0f - 0.5f * (t - 3.0f) / 27.0f;
        case Pattern::Plateau: return rise;
        case Pattern::SteadyRise: return t / 30.0f;
    }
    return 0.0f;
}

struct Planted {
    std::vector<float> column;  // step-major, as line-plot tables store it
    std::vector<bool> washOut;
    size_t items = 0;
};

Planted plant(size_t items, bool offsets, float noiseLevel, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> amplitude(0.93f, 1.07f), offset(0.0f, 0.6f);
    std::normal_distribution<float> noise(0.0f, noiseLevel);
    Planted p;
    p.items = items;
    p.column.resize(kTimes.size() * items);
    for (size_t i = 0; i < items; ++i) {
        const Pattern pattern = Pattern(i % 3);
        p.washOut.push_back(pattern == Pattern::WashOut);
        const float a = amplitude(rng), b = offsets ? offset(rng) : 0.0f;
        for (size_t s = 0; s < kTimes.size(); ++s) p.column[s * items + i] = b + a * curve(pattern, kTimes[s]) + noise(rng);
    }
    return p;
}

// The wash-out target from a few control points, as a user would sketch it.
struct Brush {
    SimilarityTarget target;
    float inner, outer;
};

Brush washOutBrush(Comparison comparison, DistanceAggregation distance, float inner, float outer) {
    return {{{{0.0f, 0.0f}, {3.0f, 1.0f}, {30.0f, 0.5f}}, comparison, distance}, inner, outer};
}

void expectFinds(const Brush& brush, const Planted& p, const char* what) {
    const std::vector<float> doi = similarityDoi(brush.target, brush.inner, brush.outer, kTimes, p.column, p.items);
    size_t truePositive = 0, selected = 0, planted = 0;
    for (size_t i = 0; i < p.items; ++i) {
        const bool hit = doi[i] >= 0.5f;
        selected += hit;
        planted += p.washOut[i];
        truePositive += hit && p.washOut[i];
    }
    ASSERT_GT(selected, 0u) << what;
    const double precision = double(truePositive) / double(selected), recall = double(truePositive) / double(planted);
    EXPECT_GE(precision, 0.95) << what;
    EXPECT_GE(recall, 0.95) << what;
}

TEST(SimilarityBrush, RawDistanceFindsWashOutCurves) {
    const Planted p = plant(3000, false, 0.02f, 1);
    expectFinds(washOutBrush(Comparison::Raw, DistanceAggregation::Average, 0.06f, 0.12f), p, "raw, average");
    expectFinds(washOutBrush(Comparison::Raw, DistanceAggregation::Maximum, 0.15f, 0.25f), p, "raw, maximum");
}

TEST(SimilarityBrush, OffsetInvariantComparisonsFindWashOutCurvesAtAnyBaseline) {
    const Planted p = plant(3000, true, 0.02f, 2);
    expectFinds(washOutBrush(Comparison::MeanAligned, DistanceAggregation::Average, 0.04f, 0.1f), p, "mean aligned");
    // Gradients suffer from noise (§3.3.2.3): on quieter curves they separate the patterns too.
    const Planted quiet = plant(3000, true, 0.01f, 3);
    expectFinds(washOutBrush(Comparison::Gradient, DistanceAggregation::Average, 0.008f, 0.016f), quiet, "gradient");
    // Without alignment the baselines push most wash-out curves out of the brush.
    const Brush rawBrush = washOutBrush(Comparison::Raw, DistanceAggregation::Average, 0.06f, 0.12f);
    const std::vector<float> raw = similarityDoi(rawBrush.target, rawBrush.inner, rawBrush.outer, kTimes, p.column, p.items);
    size_t found = 0;
    for (size_t i = 0; i < p.items; ++i) found += p.washOut[i] && raw[i] >= 0.5f;
    EXPECT_LT(found, p.items / 3 / 2);
}

TEST(SimilarityBrush, DistancesWeighSampleIntervals) {
    const SimilarityTarget brush{{{0.0f, 0.0f}, {10.0f, 0.0f}}, Comparison::Raw, DistanceAggregation::Average};
    // Off by 1 on the first of three samples at t = 0, 1, 10: its weight is 0.5 of the 10.
    const std::vector<float> times = {0.0f, 1.0f, 10.0f};
    EXPECT_FLOAT_EQ(similarityDistance(brush, times, std::vector<float>{1.0f, 0.0f, 0.0f}), 0.05f);
    EXPECT_FLOAT_EQ(similarityDistance(brush, times, std::vector<float>{0.0f, 0.0f, 1.0f}), 0.45f);
    SimilarityTarget maximum = brush;
    maximum.distance = DistanceAggregation::Maximum;
    EXPECT_FLOAT_EQ(similarityDistance(maximum, times, std::vector<float>{0.0f, 0.0f, 1.0f}), 1.0f);
    // Mean alignment and gradients ignore a constant offset.
    SimilarityTarget aligned = brush;
    aligned.comparison = Comparison::MeanAligned;
    EXPECT_NEAR(similarityDistance(aligned, times, std::vector<float>{3.0f, 3.0f, 3.0f}), 0.0f, 1e-6f);
    SimilarityTarget gradient = brush;
    gradient.comparison = Comparison::Gradient;
    EXPECT_NEAR(similarityDistance(gradient, times, std::vector<float>{3.0f, 3.0f, 3.0f}), 0.0f, 1e-6f);
    // Only the common interval counts: a target over [0, 1] ignores the sample at t = 10.
    const SimilarityTarget shortTarget{{{0.0f, 0.0f}, {1.0f, 0.0f}}, Comparison::Raw, DistanceAggregation::Maximum};
    EXPECT_FLOAT_EQ(similarityDistance(shortTarget, times, std::vector<float>{0.0f, 0.0f, 9.0f}), 0.0f);
    EXPECT_TRUE(std::isnan(similarityDistance(brush, times, std::vector<float>{0.0f, NAN, 0.0f})));
}

TEST(SimilarityBrush, TwoThresholdsGiveASmoothDoi) {
    const SimilarityTarget target{{{0.0f, 0.0f}, {1.0f, 0.0f}}, Comparison::Raw, DistanceAggregation::Maximum};
    const std::vector<float> times = {0.0f, 1.0f};
    // Two items, distances 0.1 and 0.4: DOI 1 and 0.5.
    const std::vector<float> column = {0.1f, 0.4f, 0.0f, 0.0f};
    const std::vector<float> doi = similarityDoi(target, 0.2f, 0.6f, times, column, 2);
    EXPECT_FLOAT_EQ(doi[0], 1.0f);
    EXPECT_NEAR(doi[1], 0.5f, 1e-6f);
    EXPECT_THROW(similarityDoi({{{0.0f, 0.0f}}, Comparison::Raw, DistanceAggregation::Maximum}, 0.0f, 1.0f, times, column, 2),
                 std::invalid_argument);
    EXPECT_THROW(similarityDoi(target, 0.2f, 0.6f, times, std::vector<float>(3), 2), std::invalid_argument);
    EXPECT_THROW(similarityDoi(target, 0.7f, 0.6f, times, column, 2), std::invalid_argument);
}

}  // namespace
}  // namespace facetray::doi
