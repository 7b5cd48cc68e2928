// Smooth brushes, fuzzy norms and the feature definition tree (thesis §3.2, §3.3.2).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "doi/two_features.h"

#include "doi/feature_tree.h"

namespace facetray::doi {
namespace {

TEST(RangeBrush, OneInsideRampsBetweenZeroOutside) {
    const RangeBrush b{2.0f, 3.0f, 1.0f, 5.0f, false};
    EXPECT_FLOAT_EQ(brushDoi(b, 2.5f), 1.0f);
    EXPECT_FLOAT_EQ(brushDoi(b, 2.0f), 1.0f);
    EXPECT_FLOAT_EQ(brushDoi(b, 3.0f), 1.0f);
    EXPECT_FLOAT_EQ(brushDoi(b, 1.5f), 0.5f);
    EXPECT_FLOAT_EQ(brushDoi(b, 4.5f), 0.25f);
    EXPECT_FLOAT_EQ(brushDoi(b, 1.0f), 0.0f);
    EXPECT_FLOAT_EQ(brushDoi(b, 5.0f), 0.0f);
    EXPECT_FLOAT_EQ(brushDoi(b, -7.0f), 0.0f);
    EXPECT_FLOAT_EQ(brushDoi(b, std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(RangeBrush, BinaryAndInvertedBrushes) {
    const RangeBrush binary{2.0f, 3.0f, 2.0f, 3.0f, false};
    EXPECT_FLOAT_EQ(brushDoi(binary, 2.0f), 1.0f);
    EXPECT_FLOAT_EQ(brushDoi(binary, 1.999f), 0.0f);
    EXPECT_FLOAT_EQ(brushDoi(binary, 3.001f), 0.0f);
    // The inverted timestep brush of §4.2.2.4: zero inside the interval, one outside.
    const RangeBrush inverted{-0.1f, 0.1f, -0.2f, 0.2f, true};
    EXPECT_FLOAT_EQ(brushDoi(inverted, 0.0f), 0.0f);
    EXPECT_FLOAT_EQ(brushDoi(inverted, 0.15f), 0.5f);
    EXPECT_FLOAT_EQ(brushDoi(inverted, 3.0f), 1.0f);
}

TEST(FuzzyNorms, MinMaxAndProductProbabilisticSum) {
    EXPECT_FLOAT_EQ(fuzzyAnd(AndNorm::Minimum, 0.3f, 0.6f), 0.3f);
    EXPECT_FLOAT_EQ(fuzzyAnd(AndNorm::Product, 0.5f, 0.6f), 0.3f);
    EXPECT_FLOAT_EQ(fuzzyOr(OrNorm::Maximum, 0.3f, 0.6f), 0.6f);
    EXPECT_FLOAT_EQ(fuzzyOr(OrNorm::ProbabilisticSum, 0.5f, 0.6f), 0.8f);
}

using fixtures::twoFeatures;

TEST(FeatureTree, AndWithinFeaturesOrAcrossThem) {
    FeatureSet set = twoFeatures();
    // Columns per criterion in feature order: a, b, a.
    const std::vector<float> a = {0.5f, 0.5f, 4.5f, 5.5f, 0.5f};
    const std::vector<float> b = {15.0f, 7.5f, 15.0f, 100.0f, 25.0f};
    const std::vector<std::vector<float>> columns = {a, b, a};
    const std::vector<float> doi = evaluateDoi(set, columns);
    const std::vector<float> expected = {1.0f, 0.5f, 0.5f, 1.0f, 0.5f};
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(doi[i], expected[i]) << i;
    set.andNorm = AndNorm::Product;
    set.orNorm = OrNorm::ProbabilisticSum;
    // Item 1: 1 * 0.5 = 0.5 from the first feature, 0 from the second.
    EXPECT_FLOAT_EQ(evaluateDoi(set, columns)[1], 0.5f);
    // Item 2: first feature 0 (a outside [0, 1]), second 0.5: 0 + 0.5 - 0.
    EXPECT_FLOAT_EQ(evaluateDoi(set, columns)[2], 0.5f);
}

TEST(FeatureTree, ChecksColumnsAndBrushes) {
    const FeatureSet set = twoFeatures();
    const std::vector<std::vector<float>> two = {{1.0f}, {1.0f}};
    EXPECT_THROW(evaluateDoi(set, two), std::invalid_argument);
    const std::vector<std::vector<float>> ragged = {{1.0f}, {1.0f, 2.0f}, {1.0f}};
    EXPECT_THROW(evaluateDoi(set, ragged), std::invalid_argument);
    FeatureSet bad = set;
    bad.features[1].criteria[0].brush.outerLo = 5.5f;  // outer no longer holds inner
    EXPECT_THROW(validate(bad), std::invalid_argument);
    bad = set;
    bad.features[0].criteria.clear();
    EXPECT_THROW(validate(bad), std::invalid_argument);
    EXPECT_NO_THROW(validate(set));
}

}  // namespace
}  // namespace facetray::doi
