#include <cmath>

#include <gtest/gtest.h>

#include "lines/two_columns.h"

#include "lines/binning.h"
#include "lines/synthetic_filter.h"
#include "lines/tensor_accumulation.h"

namespace facetray::lines {
namespace {

using fixtures::twoColumns;

TEST(Binning, AxisPairCountsAndDoi) {
    const Table t = twoColumns({0.0f, 0.1f, 0.99f, 1.0f, NAN, 0.5f}, {0.0f, 0.05f, 1.0f, 1.0f, 0.5f, 2.0f});
    // (doi_c, doi_d, doi_s) per row: three different levels, summed in six DOI binmaps.
    const std::vector<DoiTriple> doi = {{1.0f, 0.5f, 1.0f}, {0.0f, 0.0f, 0.5f}, {0.5f, 0.0f, 0.5f}, 1.0f, 1.0f, 1.0f};
    LineView view{ViewKind::ParallelCoordinates, {"a", "b"}, {std::pair(0.0f, 1.0f), std::pair(0.0f, 1.0f)}};
    const auto groups = segmentGroups(t, view, doi);
    ASSERT_EQ(groups.size(), 1u);
    const Binmap map = binAxisPair(groups[0], 4);
    // (0, 0) twice in bin (0, 0); (0.99, 1) and (1, 1) in bin (3, 3); (0.5, 2 -> clamped) in (2, 3).
    EXPECT_EQ(map.counts[0], 2u);
    EXPECT_EQ(map.counts[3 * 4 + 3], 2u);
    EXPECT_EQ(map.counts[3 * 4 + 2], 1u);
    uint32_t total = 0;
    for (uint32_t c : map.counts) total += c;
    EXPECT_EQ(total, 5u);  // the NaN row is skipped
    EXPECT_FLOAT_EQ(map.doiSum0[0].criterion, 1.0f);
    EXPECT_FLOAT_EQ(map.doiSum0[0].feature, 0.5f);
    EXPECT_FLOAT_EQ(map.doiSum0[0].set, 1.5f);
    EXPECT_FLOAT_EQ(map.doiSum1[15].criterion, 1.5f);
    EXPECT_FLOAT_EQ(map.doiSum1[15].feature, 1.0f);
    EXPECT_FLOAT_EQ(map.doiSum1[15].set, 1.5f);

    BinningStats stats;
    const auto segments = binSegments(groups, 4, &stats);
    EXPECT_EQ(stats.inputSegments, 5u);
    ASSERT_EQ(stats.outputSegments, 3u);
    ASSERT_EQ(segments.size(), 3u);
    EXPECT_FLOAT_EQ(segments[0].y0, 0.125f);
    EXPECT_FLOAT_EQ(segments[0].count, 2.0f);
    EXPECT_FLOAT_EQ(segments[0].doi0.criterion, 0.5f);
    EXPECT_FLOAT_EQ(segments[0].doi0.feature, 0.25f);
    EXPECT_FLOAT_EQ(segments[0].doi0.set, 0.75f);
    EXPECT_FLOAT_EQ(segments[0].x1, 1.0f);
}

// Binned and exact parallel coordinates put the same weight in every column (every line runs
// between the same axes); per column, the mean row of the lines differs by at most half a bin.
TEST(Binning, ErrorAgainstExactIsBoundedByTheBinSize) {
    const Table t = generateSyntheticFilter({3000, 4, 5});
    LineView view{ViewKind::ParallelCoordinates, {"soot", "temperature", "oxygen"}, {}};
    const auto groups = segmentGroups(t, view, {});
    // Axes 196 pixels apart, 92 pixels high: every line runs more along x than along y.
    const PlotFrame frame{400, 100, 4.0f};
    const uint32_t bins = 64;
    const auto binned = accumulateTensors(toPixels(binSegments(groups, bins), frame), frame.width, frame.height).context;
    const auto exact = accumulateTensors(toPixels(exactSegments(groups), frame), frame.width, frame.height).context;
    const float halfBinPixels = 0.5f * (float(frame.height) - 2.0f * frame.margin) / float(bins);
    for (uint32_t x = 0; x < frame.width; ++x) {
        double nb = 0, ne = 0, yb = 0, ye = 0;
        for (uint32_t y = 0; y < frame.height; ++y) {
            nb += binned.at(x, y)[3], ne += exact.at(x, y)[3];
            yb += y * binned.at(x, y)[3], ye += y * exact.at(x, y)[3];
        }
        ASSERT_NEAR(nb, ne, 1e-3 * ne) << "column " << x;  // shares of a parallelogram round to 1/256
        if (ne > 0) {
            EXPECT_LE(std::abs(yb / nb - ye / ne), halfBinPixels + 0.5) << "column " << x;
        }
    }
}

TEST(Binning, PhaseSpaceBinsAllFourEnds) {
    Table t = generateSyntheticFilter({500, 3, 2});
    LineView view{ViewKind::PhaseSpace, {"temperature", "oxygen"}, {}};
    const auto groups = segmentGroups(t, view, {});
    ASSERT_EQ(groups.size(), 2u);
    BinningStats stats;
    const auto coarse = binSegments(groups, 2, &stats);
    EXPECT_EQ(stats.inputSegments, 1000u);
    EXPECT_LE(coarse.size(), 2u * 16u);  // 2^4 keys per group at most
    float total = 0;
    for (const auto& s : coarse) {
        total += s.count;
        for (float c : {s.x0, s.y0, s.x1, s.y1}) EXPECT_TRUE(c == 0.25f || c == 0.75f) << c;
    }
    EXPECT_EQ(total, 1000.0f);
}

TEST(Binning, TimeSeriesGroupsFollowTheSteps) {
    const Table t = generateSyntheticFilter({100, 5, 1});
    const auto groups = segmentGroups(t, {ViewKind::TimeSeries, {"soot"}, {}}, {});
    ASSERT_EQ(groups.size(), 4u);
    EXPECT_FLOAT_EQ(groups[1].x0.constant, 0.25f);
    EXPECT_FLOAT_EQ(groups[1].x1.constant, 0.5f);
    EXPECT_EQ(groups[1].y0.values, t.column("soot").data() + 100);
    EXPECT_THROW(segmentGroups(t, {ViewKind::TimeSeries, {"soot", "oxygen"}, {}}, {}), std::runtime_error);
    EXPECT_THROW(segmentGroups(t, {ViewKind::PhaseSpace, {"soot", "nothing"}, {}}, {}), std::runtime_error);
}

}  // namespace
}  // namespace facetray::lines
