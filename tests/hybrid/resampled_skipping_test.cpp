// Empty-space skipping in resampled bricks (empty_space.h: resampledOccupancyWords): macro
// cells whose scalars map to zero opacity or whose DOI is 0 throughout are empty, and the
// march that jumps over them composites exactly the image of the march that samples them.
#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/generators/generate.h"
#include "volume/boundary_shell.h"
#include "volume/empty_space.h"
#include "volume/resampled_march_reference.h"

namespace facetray::volume {
namespace {

TEST(ResampledSkipping, JumpingOverEmptyMacroCellsLeavesTheImageAsItIs) {
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=800&seed=3");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, 2000);
    ASSERT_EQ(bricked.bricks.size(), 1u);
    const mesh::bricks::Brick& brick = bricked.bricks[0];
    const BoundaryShell shell = makeBoundaryShell(brick);
    // 4 x 4 x 4 macro cells of 8^3 voxel cells. The scalar rises along x from 0 to 1; the DOI
    // is 0 in the first macro cell layer along z (voxels z <= 8).
    const ResampleGrid grid{glm::vec3(brick.box.lo), glm::vec3(brick.box.hi), glm::uvec3(33, 33, 33)};
    std::vector<glm::vec2> voxels;
    for (uint32_t z = 0; z < 33; ++z)
        for (uint32_t y = 0; y < 33; ++y)
            for (uint32_t x = 0; x < 33; ++x) voxels.emplace_back(float(x) / 32.0f, z <= 8 ? 0.0f : 1.0f);
    ResampledBrickParams params = makeResampledBrickParams(brick.box, &grid, false);

    scene::Camera camera;
    camera.position = {-1.3f, 1.7f, -1.9f};  // rays cross the empty macro cells first
    camera.focal_point = {0.5f, 0.5f, 0.5f};
    scene::TransferFunction transfer;
    transfer.colors = {{0.0f, {0.2f, 0.3f, 0.8f}}, {1.0f, {0.9f, 0.3f, 0.1f}}};
    // Nothing up to 0.26, just past the first macro cell along x (0.25 and the lookup margin),
    // and opaque soon after: a march that jumped too far would miss that.
    transfer.opacity = {{0.0f, 0.0f}, {0.26f, 0.0f}, {0.28f, 0.8f}, {1.0f, 0.8f}};
    transfer.unit_distance = 0.2f;
    const std::vector<glm::vec4> table = transfer.sampleTable();
    MarchSettings settings;
    settings.step = 0.02f;
    settings.boundary = BoundaryStyle::Silhouette;
    const uint32_t size = 32;
    const MarchFrame frame = makeMarchFrame(camera, transfer, settings, table.size(), size, size);

    const std::vector<uint32_t> occupancy =
        resampledOccupancyWords(voxels, grid.resolution, glm::vec3(params.voxelScale), frame, table);
    ASSERT_EQ(occupancy.size(), occupancyWordCount(grid.resolution));
    ASSERT_EQ(occupancy.size(), 8u + 4u * 4u * 4u);
    const auto flag = [&](uint32_t i, uint32_t j, uint32_t k) { return occupancy[8 + i + 4 * (j + 4 * k)]; };
    EXPECT_EQ(flag(0, 2, 2), 0u) << "low scalars: zero opacity";
    EXPECT_EQ(flag(1, 2, 2), 1u);
    EXPECT_EQ(flag(3, 2, 0), 0u) << "DOI 0 throughout";
    EXPECT_EQ(flag(3, 2, 1), 1u) << "DOI 0 only in part of it";
    EXPECT_EQ(std::count(occupancy.begin() + 8, occupancy.end(), 0u), 16 + 12);

    AccumulationImage sampled(size, size), skipped(size, size);
    renderResampledBrickReference(shell, voxels, params, frame, table, 4, sampled);
    params.resolution.w = 1;
    renderResampledBrickReference(shell, voxels, params, frame, table, 4, skipped, {}, occupancy);
    size_t covered = 0;
    for (size_t i = 0; i < sampled.pixels.size(); ++i) {
        EXPECT_EQ(skipped.pixels[i], sampled.pixels[i]) << "pixel " << i;
        covered += sampled.pixels[i].a > 0.05f ? 1 : 0;
    }
    EXPECT_GT(covered, size * size / 8) << "the volume shows, or the test proves nothing";
}

}  // namespace
}  // namespace facetray::volume
