// Scatterplots and histograms binned at pixel resolution, with the DOI sums the four-level
// colouring reads.
#include <cmath>

#include <gtest/gtest.h>

#include "lines/two_columns.h"

#include "lines/point_views.h"

namespace facetray::lines {
namespace {

using fixtures::twoColumns;

TEST(Scatterplot, RowsLandOnTheirPixelsWithTheirDoi) {
    const Table t = twoColumns({0.0f, 0.95f, 0.95f, 0.5f, NAN}, {0.0f, 0.95f, 0.95f, 2.0f, 0.0f});
    const LineView view{ViewKind::Scatterplot, {"a", "b"}, {std::pair(0.0f, 1.0f), std::pair(0.0f, 1.0f)}};
    const std::vector<DoiTriple> doi = {{1.0f, 0.0f, 0.5f}, 1.0f, {0.5f, 0.5f, 0.5f}, 0.0f, 1.0f};
    const FloatImage image = scatterplotImage(t, view, doi, {12, 12, 1.0f});  // a 10 x 10 plot area
    // (0, 0): the bottom-left pixel of the area; (0.95, 0.95) twice at the top right; b = 2
    // clamps to the top row; the NaN row is left out.
    EXPECT_EQ(image.at(1, 10)[3], 1.0f);
    EXPECT_EQ(image.at(1, 10)[0], 1.0f);
    EXPECT_EQ(image.at(1, 10)[1], 0.0f);
    EXPECT_EQ(image.at(1, 10)[2], 0.5f);
    EXPECT_EQ(image.at(10, 1)[3], 2.0f);
    EXPECT_EQ(image.at(10, 1)[1], 1.5f);
    EXPECT_EQ(image.at(6, 1)[3], 1.0f);
    float total = 0.0f;
    for (size_t p = 0; p < image.pixelCount(); ++p) total += image.values[4 * p + 3];
    EXPECT_EQ(total, 4.0f);
    EXPECT_THROW(scatterplotImage(t, {ViewKind::Scatterplot, {"a"}, {}}, doi, {12, 12, 1.0f}), std::runtime_error);
}

TEST(Histogram, BarsStackTheLevelsFromTheBottom) {
    // Bin 0 (a < 0.5): four rows, one in the feature, one in another feature of the set, one
    // only in this view, one not selected. Bin 1: two rows, none selected.
    const Table t = twoColumns({0.1f, 0.2f, 0.3f, 0.4f, 0.8f, 0.9f}, std::vector<float>(6, 0.0f));
    const LineView view{ViewKind::Histogram, {"a"}, {std::pair(0.0f, 1.0f)}};
    const std::vector<DoiTriple> doi = {1.0f, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}, 0.0f, 0.0f, 0.0f};
    const FloatImage image = histogramImage(t, view, doi, 2, {8, 10, 0.0f});
    // Bin 0 covers columns 0-3 with a bar of the full 10 rows: rows 9-8 feature (1, 1, 1),
    // 7-5 set (0, 0, 1), 4-3 criterion (1, 0, 0), 2-0 context; shares 2.5 rows each, rounded
    // by the pixel centres.
    auto level = [&](uint32_t x, uint32_t y) {
        const float* p = image.at(x, y);
        return std::vector<float>{p[0], p[1], p[2], p[3]};
    };
    EXPECT_EQ(level(0, 9), (std::vector<float>{1, 1, 1, 1}));
    EXPECT_EQ(level(2, 8), (std::vector<float>{1, 1, 1, 1}));
    EXPECT_EQ(level(1, 6), (std::vector<float>{0, 0, 1, 1}));
    EXPECT_EQ(level(3, 3), (std::vector<float>{1, 0, 0, 1}));
    EXPECT_EQ(level(0, 0), (std::vector<float>{0, 0, 0, 1}));
    // Bin 1: half as high, all context.
    EXPECT_EQ(level(5, 9), (std::vector<float>{0, 0, 0, 1}));
    EXPECT_EQ(level(5, 5), (std::vector<float>{0, 0, 0, 1}));
    EXPECT_EQ(level(5, 4), (std::vector<float>{0, 0, 0, 0}));
}

}  // namespace
}  // namespace facetray::lines
