#include <gtest/gtest.h>

#include "volume/procedural_fields.h"

using namespace facetray::volume;

TEST(MarschnerLobb, MatchesTheClosedFormAtKnownPoints) {
    // Centre: rho_r(0) = cos(2 pi f_M) = 1, so (1 - 0 + 0.25 * 2) / 2.5.
    EXPECT_NEAR(marschnerLobb({0.0f, 0.0f, 0.0f}), 0.6f, 1e-6f);
    EXPECT_NEAR(marschnerLobb({0.0f, 0.0f, 1.0f}), 0.2f, 1e-6f);
    EXPECT_NEAR(marschnerLobb({0.0f, 0.0f, -1.0f}), 1.0f, 1e-6f);
    // r = 1: cos(pi/2) = 0, rho_r = cos(0) = 1, at z = 0: 0.6 again; r = 2/3 * ... at
    // cos(pi r / 2) = 1 / (2 f_M): rho_r = cos(pi) = -1 -> (1 + 0) / 2.5.
    EXPECT_NEAR(marschnerLobb({1.0f, 0.0f, 0.0f}), 0.6f, 1e-6f);
    const float r = 2.0f / float(M_PI) * std::acos(1.0f / 12.0f);
    EXPECT_NEAR(marschnerLobb({0.0f, r, 0.0f}), 0.4f, 1e-5f);
}

TEST(MarschnerLobb, GridSpansTheUnitCubeAtAnyResolution) {
    const ScalarGrid grid = sampleMarschnerLobb({5, 9, 3});
    EXPECT_EQ(grid.dims, glm::uvec3(5, 9, 3));
    EXPECT_EQ(grid.values.size(), 5u * 9u * 3u);
    EXPECT_EQ(grid.boundsMin(), glm::vec3(-1.0f));
    EXPECT_NEAR(grid.boundsMax().x, 1.0f, 1e-6f);
    EXPECT_NEAR(grid.boundsMax().y, 1.0f, 1e-6f);
    EXPECT_NEAR(grid.spacing.y, 0.25f, 1e-7f);
    EXPECT_NEAR(grid.at(2, 4, 1), 0.6f, 1e-6f);
    EXPECT_NEAR(grid.at(2, 4, 0), 1.0f, 1e-6f);
    const glm::vec2 range = grid.valueRange();
    EXPECT_GE(range.x, 0.0f);
    EXPECT_LE(range.y, 1.0f);
    EXPECT_THROW(sampleMarschnerLobb({1, 4, 4}), VolumeError);
}

TEST(GaussianBlobs, SameSeedSameBlobsAndGridMatchesTheSum) {
    const auto blobs = randomGaussianBlobs(6, 42);
    const auto again = randomGaussianBlobs(6, 42);
    const auto other = randomGaussianBlobs(6, 43);
    ASSERT_EQ(blobs.size(), 6u);
    for (size_t i = 0; i < blobs.size(); ++i) {
        EXPECT_EQ(blobs[i].center, again[i].center);
        EXPECT_EQ(blobs[i].sigma, again[i].sigma);
        EXPECT_GE(blobs[i].sigma, 0.1f);
        EXPECT_LE(blobs[i].sigma, 0.3f);
        EXPECT_LE(glm::abs(blobs[i].center.x), 0.6f);
    }
    EXPECT_NE(blobs[0].center, other[0].center);

    const std::vector<GaussianBlob> single = {{{0.0f, 0.0f, 0.0f}, 0.5f, 2.0f}};
    EXPECT_NEAR(gaussianBlobSum(single, {0.0f, 0.0f, 0.0f}), 2.0f, 1e-6f);
    EXPECT_NEAR(gaussianBlobSum(single, {0.5f, 0.0f, 0.0f}), 2.0f * std::exp(-0.5f), 1e-6f);

    const ScalarGrid grid = sampleGaussianBlobs({7, 7, 7}, blobs);
    for (uint32_t k = 0; k < 7; k += 3)
        for (uint32_t i = 0; i < 7; i += 2)
            EXPECT_FLOAT_EQ(grid.at(i, 5, k), gaussianBlobSum(blobs, grid.position(i, 5, k)));
}
