// Resample splatting (thesis §2.3.1.5): eq. 2.13 resolutions, splats that reach the eight
// voxels around a small cell, and the GPU pass against the C++ reference.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/generators/generate.h"
#include "support/gpu_test.h"
#include "volume/resample_splat_pass.h"
#include "volume/resample_splat_reference.h"

namespace facetray::volume {
namespace {

TEST(ResampleResolution, FollowsEquation213RoundedUpToPowersOfTwo) {
    EXPECT_EQ(resampleResolution(1000, {1.0, 1.0, 1.0}), glm::uvec3(16, 16, 16));
    // x = cbrt(1000 * 16) = 25.2, y = sqrt(1000 / 25.2) = 6.3, z = 6.3.
    EXPECT_EQ(resampleResolution(1000, {4.0, 1.0, 1.0}), glm::uvec3(32, 8, 8));
    EXPECT_EQ(resampleResolution(1, {1.0, 1.0, 1.0}), glm::uvec3(2, 2, 2));
    EXPECT_EQ(resampleResolution(64, {1.0, 1.0, 1.0}), glm::uvec3(4, 4, 4));  // exactly 4: not rounded up
}

TEST(ResampleReference, ACellMuchSmallerThanAVoxelReachesTheEightAroundIt) {
    const ResampleGrid grid{glm::vec3(0.0f), glm::vec3(1.0f), glm::uvec3(4)};  // voxels every 1/3
    BrickSplats splats;
    splats.scalarRange = {10.0f, 20.0f};
    splats.splats.push_back({glm::vec4(0.4f, 0.45f, 0.5f, 1e-4f + glm::length(grid.spacing())),
                             glm::vec4(0.25f, 0.75f, 1.0f / 1024.0f, 0.0f)});
    const std::vector<glm::vec2> voxels = resampleReference(splats, grid);
    for (uint32_t z = 0; z < 4; ++z)
        for (uint32_t y = 0; y < 4; ++y)
            for (uint32_t x = 0; x < 4; ++x) {
                const glm::vec2 v = voxels[x + 4 * (y + 4 * z)];
                const bool around = x >= 1 && x <= 2 && y >= 1 && y <= 2 && z >= 1 && z <= 2;
                if (around) {
                    EXPECT_NEAR(v.x, 12.5f, 1e-4f) << x << y << z;
                    EXPECT_NEAR(v.y, 0.75f, 1e-6f);
                } else if (x == 0 && y == 0 && z == 0) {
                    EXPECT_EQ(v, glm::vec2(10.0f, 0.0f)) << "beyond the support: no splat reaches it";
                }
            }
}

TEST(ResampleReference, WeightsFallOffAndNormalise) {
    EXPECT_FLOAT_EQ(splatWeight(0.0f, 2.0f), 1.0f);
    EXPECT_NEAR(splatWeight(4.0f, 2.0f), std::exp(-2.0f), 1e-7f);
    EXPECT_EQ(splatWeight(4.01f, 2.0f), 0.0f);
    // Two splats over one voxel: the value is their weighted mean.
    const ResampleGrid grid{glm::vec3(0.0f), glm::vec3(1.0f), glm::uvec3(2)};
    BrickSplats splats;
    splats.scalarRange = {0.0f, 1.0f};
    splats.splats.push_back({glm::vec4(0.0f, 0.0f, 0.0f, 0.5f), glm::vec4(0.0f, 1.0f, 1.0f, 0.0f)});
    splats.splats.push_back({glm::vec4(0.0f, 0.0f, 0.0f, 0.5f), glm::vec4(1.0f, 0.0f, 0.5f, 0.0f)});
    EXPECT_NEAR(resampleReference(splats, grid)[0].x, 1.0f / 3.0f, 1e-6f);
    EXPECT_NEAR(resampleReference(splats, grid)[0].y, 2.0f / 3.0f, 1e-6f);
}

class ResampleSplatPassTest : public testing::GpuTest {};

TEST_F(ResampleSplatPassTest, MatchesTheReferenceOnAPolyhedralBrick) {
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=1500&seed=4");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, 600);
    ASSERT_GT(bricked.bricks.size(), 1u);
    const CellShapes shapes = cellShapes(mesh);
    const mesh::FieldData pressure = mesh.fields.load(mesh, "pressure", "1");
    for (const uint32_t b : {0u, uint32_t(bricked.bricks.size() - 1)}) {
        const mesh::bricks::Brick& brick = bricked.bricks[b];
        std::vector<glm::vec2> values;
        for (uint32_t c : brick.globalCells) values.push_back({pressure.values[c], float(c % 5) / 4.0f});
        const ResampleGrid grid{glm::vec3(brick.box.lo), glm::vec3(brick.box.hi),
                                resampleResolution(uint32_t(brick.globalCells.size()), brick.box.extent())};
        const BrickSplats splats = makeBrickSplats(brick, shapes, values, grid);
        const std::vector<glm::vec2> expected = resampleReference(splats, grid);

        gpu::Buffer splatBuffer(context(), splats.splats.size() * sizeof(Splat));
        splatBuffer.upload(splats.splats.data(), splatBuffer.size());
        gpu::Buffer sums(context(), expected.size() * 12);
        gpu::Buffer voxels(context(), expected.size() * sizeof(glm::vec2));
        ResamplePipelines pipelines(context());
        graph::FrameGraph graph;
        const auto out = addResampleSplat(graph, pipelines, graph.importBuffer("splats", splatBuffer),
                                          graph.importBuffer("sums", sums), graph.importBuffer("voxels", voxels), grid,
                                          splats);
        graph.markOutput(out);
        graph::ResourcePool pool(context());
        graph.execute(context(), pool, {.timestamps = false});
        const std::vector<glm::vec2> actual = voxels.download<glm::vec2>();

        const float width = splats.scalarRange.y - splats.scalarRange.x;
        ASSERT_GT(width, 0.0f);
        size_t reached = 0;
        for (size_t i = 0; i < expected.size(); ++i) {
            EXPECT_NEAR(actual[i].x, expected[i].x, 2e-4f * width) << "brick " << b << " voxel " << i;
            EXPECT_NEAR(actual[i].y, expected[i].y, 2e-4f) << "brick " << b << " voxel " << i;
            reached += expected[i].y > 0.0f ? 1 : 0;
        }
        EXPECT_GT(reached, expected.size() / 4) << "the splats must cover much of the brick";
    }
}

}  // namespace
}  // namespace facetray::volume
