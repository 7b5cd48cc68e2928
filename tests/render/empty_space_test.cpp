// Macro cells for empty-space skipping: their value ranges cover every voxel trilinear
// interpolation inside them reads, and "empty" means every value maps to zero opacity.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "volume/empty_space.h"
#include "volume/optical_model.h"

namespace facetray::volume {
namespace {

TEST(EmptySpace, MacroCellRangesCoverTheVoxelsTheyRead) {
    const glm::uvec3 res(18, 9, 10);  // 17 x 8 x 9 voxel cells -> 3 x 1 x 2 macro cells
    std::vector<float> voxels(size_t(res.x) * res.y * res.z, 0.0f);
    voxels[16 + res.x * (0 + res.y * 0)] = 5.0f;  // x = 16: read by voxel cells 15 (macro 1) and 16 (macro 2)
    voxels[8 + res.x * (8 + res.y * 9)] = -2.0f;  // x = 8 on the last planes: macros 0 and 1 of z-layer 1
    const MacroCellGrid grid = buildMacroCells(voxels, res);
    ASSERT_EQ(grid.dims, glm::uvec3(3, 1, 2));
    auto range = [&](uint32_t i, uint32_t k) { return grid.range[i + 3 * k]; };
    EXPECT_EQ(range(0, 0), glm::vec2(0.0f, 0.0f));
    EXPECT_EQ(range(1, 0), glm::vec2(0.0f, 5.0f));
    EXPECT_EQ(range(2, 0), glm::vec2(0.0f, 5.0f));
    EXPECT_EQ(range(0, 1), glm::vec2(-2.0f, 0.0f));
    EXPECT_EQ(range(1, 1), glm::vec2(-2.0f, 0.0f));
    EXPECT_EQ(range(2, 1), glm::vec2(0.0f, 0.0f));
}

TEST(EmptySpace, OnlyRangesMappingToZeroOpacityAreEmpty) {
    // Opacity only between windowed 0.5 and 0.6 (a table of 11 entries, one per 0.1).
    std::vector<glm::vec4> table(11, glm::vec4(1, 1, 1, 0));
    table[5].a = 0.2f;
    table[6].a = 0.4f;
    const float s_min = 10.0f, inverse_width = 1.0f / 10.0f;  // window [10, 20]
    EXPECT_FALSE(rangeMayBeVisible(10.0f, 12.0f, s_min, inverse_width, table));
    EXPECT_FALSE(rangeMayBeVisible(19.0f, 25.0f, s_min, inverse_width, table));
    EXPECT_TRUE(rangeMayBeVisible(15.5f, 15.6f, s_min, inverse_width, table));
    EXPECT_TRUE(rangeMayBeVisible(0.0f, 30.0f, s_min, inverse_width, table));  // spans the band
    EXPECT_TRUE(rangeMayBeVisible(13.9f, 14.0f, s_min, inverse_width, table));  // next to the band: kept (margin)
}

TEST(EmptySpace, ScalarRangeOfBrickValues) {
    const std::vector<glm::vec2> values = {{3.0f, 1.0f}, {-1.0f, 0.0f}, {7.5f, 0.5f}};
    EXPECT_EQ(scalarRange(values), glm::vec2(-1.0f, 7.5f));
    const glm::vec2 none = scalarRange({});
    EXPECT_GT(none.x, none.y);
    const std::vector<glm::vec2> withNan = {{3.0f, 1.0f}, {NAN, 1.0f}};
    EXPECT_TRUE(std::isnan(scalarRange(withNan).x));
}

TEST(EmptySpace, UnstructuredBricksAreLeftOutOnlyWhereNothingCanShow) {
    std::vector<glm::vec4> table(11, glm::vec4(1, 1, 1, 0));
    table[5].a = 0.2f;  // opacity only about windowed 0.5
    MarchFrame frame{};
    frame.window_and_step = {10.0f, 1.0f / 10.0f, 1.0f, 0.1f};  // window [10, 20]
    frame.mode_table_size = {uint32_t(MarchMode::EmissionAbsorption), 11u, 8u, 8u};
    frame.boundary.w = float(uint32_t(BoundaryStyle::None));
    const glm::vec2 cool(10.0f, 12.0f), warm(14.0f, 16.0f);
    EXPECT_FALSE(unstructuredBrickMayBeVisible(cool, true, frame, table));
    EXPECT_TRUE(unstructuredBrickMayBeVisible(warm, true, frame, table));
    EXPECT_TRUE(unstructuredBrickMayBeVisible(cool, false, frame, table)) << "mean value samples may leave the range";
    EXPECT_TRUE(unstructuredBrickMayBeVisible(glm::vec2(NAN), true, frame, table));
    EXPECT_FALSE(unstructuredBrickMayBeVisible(scalarRange({}), true, frame, table)) << "no values, no cells";
    MarchFrame boundary = frame;
    boundary.boundary.w = float(uint32_t(BoundaryStyle::Silhouette));
    EXPECT_TRUE(unstructuredBrickMayBeVisible(cool, true, boundary, table)) << "the boundary still shows";
    MarchFrame mip = frame;
    mip.mode_table_size.x = uint32_t(MarchMode::MaximumIntensity);
    EXPECT_TRUE(unstructuredBrickMayBeVisible(cool, true, mip, table)) << "maximum intensity ignores opacity";
}

}  // namespace
}  // namespace facetray::volume
