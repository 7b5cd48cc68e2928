// Macro cells for empty-space skipping: their value ranges cover every voxel trilinear
// interpolation inside them reads, and "empty" means every value maps to zero opacity.
#include <gtest/gtest.h>

#include "volume/empty_space.h"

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

}  // namespace
}  // namespace facetray::volume
