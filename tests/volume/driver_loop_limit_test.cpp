// What keeps the passes' loops under llvmpipe's 65535 iterations: the row slices stay under
// the budget with as few slices as that takes, and the span bound holds for every pair of
// points in the bounds that lie no further apart than the length it is given.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "volume/driver_loop_limit.h"

namespace facetray::volume {
namespace {

TEST(RowSlices, KeepEveryInvocationUnderTheDriversLoopLimit) {
    for (uint32_t rows : {1u, 40u, 512u, 4096u})
        for (uint32_t columns : {1u, 64u, 1024u, 4096u})
            for (uint32_t triangles : {0u, 1u, 2u, 12u}) {
                const uint32_t slices = rowSlices(rows, columns, triangles);
                ASSERT_GE(slices, 1u);
                ASSERT_LE(slices, rows);
                const uint64_t perRow = uint64_t(std::max(triangles, 1u)) * (columns + 1);
                const auto iterations = [&](uint32_t n) { return (rows + n - 1) / n * perRow; };
                if (perRow <= kLoopIterationBudget) {
                    EXPECT_LE(iterations(slices), kLoopIterationBudget) << rows << " x " << columns;
                }
                if (slices > 1) {
                    EXPECT_GT(iterations(slices - 1), kLoopIterationBudget) << rows << " x " << columns;
                }
            }
}

TEST(SharedRowSlices, KeepEverySubgroupUnderTheDriversLoopLimit) {
    for (uint32_t lanes : {1u, 8u, 32u})
        for (uint32_t rows : {1u, 40u, 512u, 4096u})
            for (uint32_t columns : {1u, 64u, 1024u, 4096u})
                for (uint32_t triangles : {0u, 1u, 2u, 12u, 400u}) {
                    const uint32_t slices = sharedRowSlices(rows, columns, triangles, lanes);
                    ASSERT_GE(slices, 1u);
                    ASSERT_LE(slices, rows);
                    // Per triangle step: 1, the tile scan, up to 2 lanes for the small triangles' loops,
                    // and for every lane's triangle as large as the slice allows 1 + ceil(pixels / lanes)
                    // (less than 2 + pixels / lanes).
                    const auto iterations = [&](uint32_t n) {
                        const uint64_t pixels = uint64_t((rows + n - 1) / n) * columns;
                        return uint64_t(std::max(triangles, 1u)) * (1 + kSharedTileScanIterations + 4 * lanes + pixels);
                    };
                    if (iterations(rows) <= kLoopIterationBudget) {
                        EXPECT_LE(iterations(slices), kLoopIterationBudget) << rows << " x " << columns;
                    }
                    if (slices > 1) {
                        EXPECT_GT(iterations(slices - 1), kLoopIterationBudget) << rows << " x " << columns;
                    }
                }
}

// Continuous pixel coordinates of p, as the shaders project (perspective: onto the image
// plane at distance 1).
glm::dvec2 pixelOf(const scene::PackedCamera& camera, const glm::dvec3& p) {
    const glm::dvec3 dx(glm::vec3(camera.pixel_dx)), dy(glm::vec3(camera.pixel_dy));
    glm::dvec3 q = p - glm::dvec3(glm::vec3(camera.eye));
    if (camera.eye.w == 0.0f) q /= glm::dot(q, glm::dvec3(glm::vec3(camera.forward)));
    q -= glm::dvec3(glm::vec3(camera.corner));
    return {glm::dot(q, dx) / glm::dot(dx, dx), glm::dot(q, dy) / glm::dot(dy, dy)};
}

TEST(LargestSpanPixels, BoundsThePixelsBetweenPointsNoFurtherApartThanTheLength) {
    mesh::Bounds bounds;
    bounds.extend({-1.0, -0.5, -2.0});
    bounds.extend({1.5, 0.8, 0.5});
    constexpr double kLength = 0.4;
    scene::Camera perspective, oblique, orthographic;
    perspective.position = {0.3f, 0.2f, 4.0f};
    oblique.position = {4.0f, 3.0f, 3.0f};
    oblique.focal_point = {-1.0f, 0.0f, -1.0f};
    oblique.view_angle_deg = 60.0f;
    orthographic.position = {2.0f, 1.0f, 3.0f};
    orthographic.projection = scene::Projection::Orthographic;
    orthographic.parallel_scale = 1.5f;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const scene::Camera& camera : {perspective, oblique, orthographic}) {
        const scene::PackedCamera packed = camera.packed(320, 240);
        const float bound = largestSpanPixels(bounds, kLength, packed);
        ASSERT_TRUE(std::isfinite(bound));
        double largest = 0.0;
        for (int i = 0; i < 20000; ++i) {
            const glm::dvec3 p = bounds.lo + glm::dvec3(unit(random), unit(random), unit(random)) * bounds.extent();
            const glm::dvec3 direction = glm::normalize(glm::dvec3(unit(random), unit(random), unit(random)) - 0.5);
            const glm::dvec3 q = p + kLength * unit(random) * direction;
            if (glm::any(glm::lessThan(q, bounds.lo)) || glm::any(glm::greaterThan(q, bounds.hi))) continue;
            const glm::dvec2 span = glm::abs(pixelOf(packed, p) - pixelOf(packed, q));
            largest = std::max({largest, span.x, span.y});
        }
        EXPECT_LE(largest, double(bound));
        EXPECT_GT(largest, 0.25 * double(bound)) << "a bound this loose would slice for nothing";
    }
    // The eye inside the bounds: a segment may cover the whole image.
    scene::Camera inside;
    inside.position = {0.0f, 0.0f, 0.0f};
    inside.focal_point = {0.0f, 0.0f, -1.0f};
    EXPECT_TRUE(std::isinf(largestSpanPixels(bounds, kLength, inside.packed(320, 240))));
    EXPECT_TRUE(std::isinf(largestSpanPixels(mesh::Bounds{}, kLength, perspective.packed(320, 240))));
}

TEST(CoveredSide, IsTheSpanWithItsMarginOrTheWholeSide) {
    EXPECT_EQ(coveredSide(10.2f, 3u, 512u), 14u);
    EXPECT_EQ(coveredSide(509.5f, 3u, 512u), 512u);
    EXPECT_EQ(coveredSide(std::numeric_limits<float>::infinity(), 3u, 512u), 512u);
}

}  // namespace
}  // namespace facetray::volume
