// Brick importance (thesis §2.3.1.2): the three measures and their equal weighting.
#include <gtest/gtest.h>

#include <vector>

#include "volume/brick_importance.h"

namespace facetray::volume {
namespace {

TEST(BrickImportance, EntropyIsZeroForOneBinAndOneForUniformBins) {
    EXPECT_FLOAT_EQ(normalisedEntropy(std::vector<uint32_t>{0, 7, 0, 0}), 0.0f);
    EXPECT_FLOAT_EQ(normalisedEntropy(std::vector<uint32_t>{3, 3, 3, 3}), 1.0f);
    EXPECT_FLOAT_EQ(normalisedEntropy(std::vector<uint32_t>{5, 5, 0, 0}), 0.5f);  // log 2 / log 4
    EXPECT_FLOAT_EQ(normalisedEntropy(std::vector<uint32_t>{0, 0}), 0.0f);
}

TEST(BrickImportance, ConstantUninterestingBrickHasNone) {
    const std::vector<glm::vec2> values(100, glm::vec2(5.0f, 0.0f));
    const BrickImportance i = brickImportance(values, {0.0f, 10.0f});
    EXPECT_FLOAT_EQ(i.meanDoi, 0.0f);
    EXPECT_FLOAT_EQ(i.doiEntropy, 0.0f);
    EXPECT_FLOAT_EQ(i.scalarEntropy, 0.0f);
    EXPECT_FLOAT_EQ(i.value(), 0.0f);
}

TEST(BrickImportance, MeasuresAreWeightedEqually) {
    // DOI 0 and 1 in equal parts (mean 0.5, two of four bins: entropy 0.5), scalars spread
    // evenly over all four bins (entropy 1).
    std::vector<glm::vec2> values;
    for (int i = 0; i < 8; ++i) values.push_back({float(i % 4) + 0.5f, float(i % 2)});
    const BrickImportance i = brickImportance(values, {0.0f, 4.0f}, 4);
    EXPECT_FLOAT_EQ(i.meanDoi, 0.5f);
    EXPECT_FLOAT_EQ(i.doiEntropy, 0.5f);
    EXPECT_FLOAT_EQ(i.scalarEntropy, 1.0f);
    EXPECT_FLOAT_EQ(i.value(), 2.0f / 3.0f);
}

TEST(BrickImportance, ValuesOutsideTheRangeFallIntoTheEndBins) {
    const std::vector<glm::vec2> values{{-100.0f, 2.0f}, {100.0f, -1.0f}};
    const BrickImportance i = brickImportance(values, {0.0f, 1.0f}, 4);
    EXPECT_FLOAT_EQ(i.scalarEntropy, 0.5f);  // first and last bin
    EXPECT_FLOAT_EQ(i.meanDoi, 0.5f);        // DOIs clamped to [0, 1]
    EXPECT_FLOAT_EQ(brickImportance({}, {0.0f, 1.0f}).value(), 0.0f);
}

}  // namespace
}  // namespace facetray::volume
