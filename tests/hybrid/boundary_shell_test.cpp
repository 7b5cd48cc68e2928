// Boundary shells (volume/boundary_shell.h): the entry shell is entered where the brick's
// submesh is, the exit shell is left beyond every entry, and interface faces present twice
// end one interval and start the next.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/generators/generate.h"
#include "scene/camera.h"
#include "volume/boundary_shell.h"
#include "volume/ray_setup_reference.h"
#include "volume/resampled_march_reference.h"

namespace facetray::volume {
namespace {

scene::PackedCamera camera(uint32_t size) {
    scene::Camera c;
    c.position = {2.3f, 1.7f, 2.9f};
    c.focal_point = {0.5f, 0.5f, 0.5f};
    return c.packed(size, size);
}

// Where the exit search starts after entries at t (as the resampled march does).
std::vector<float> exitStart(std::vector<float> t) {
    for (float& v : t)
        if (std::isfinite(v)) v = std::bit_cast<float>(std::bit_cast<uint32_t>(v) + kShellGapUlps);
    return t;
}

TEST(BoundaryShell, EntryShellIsEnteredWhereTheSubmeshIs) {
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=800&seed=3");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, 300);
    const uint32_t size = 24;
    const std::vector<float> zero(size * size, 0.0f);
    for (const mesh::bricks::Brick& brick : bricked.bricks) {
        const BoundaryShell shell = makeBoundaryShell(brick);
        EXPECT_EQ(shell.entry.boundaryFaces.size(), brick.boundaryFaces.size());
        EXPECT_EQ(shell.bytes(), boundaryShellBytes(brick));
        // One face array for both shells: the exit entries name the same faces, turned around.
        EXPECT_EQ(shell.exit.tsfsl.words, shell.entry.tsfsl.words);
        ASSERT_EQ(shell.exit.boundaryFaces.size(), shell.entry.boundaryFaces.size());
        for (size_t f = 0; f < shell.exit.boundaryFaces.size(); ++f)
            EXPECT_EQ(shell.exit.boundaryFaces[f], shell.entry.boundaryFaces[f] | kBoundaryEntryTurnedAroundBit);
        EXPECT_EQ(shell.bytes(), 4 * shell.entry.tsfsl.words.size() + 8 * shell.entry.boundaryFaces.size() +
                                     16 * (shell.entry.tsfsl.vertices.size() / 3));  // a 16-byte texel a vertex
        EXPECT_LT(shell.bytes(), 2 * brick.deviceBytes()) << "a shell is far smaller than its brick";
        const RaySetupLayer original = referenceRaySetup(brick, camera(size), size, size, zero);
        const RaySetupLayer entry = referenceRaySetup(shell.entry, camera(size), size, size, zero);
        const RaySetupLayer exit = referenceRaySetup(shell.exit, camera(size), size, size, exitStart(entry.entryT));
        size_t entered = 0;
        for (size_t i = 0; i < zero.size(); ++i) {
            EXPECT_EQ(entry.entryT[i], original.entryT[i]) << "pixel " << i;
            EXPECT_EQ(entry.entryFace[i] & kFaceReferenceOnMeshBoundaryBit,
                      original.entryFace[i] & kFaceReferenceOnMeshBoundaryBit);
            if (!std::isfinite(entry.entryT[i])) continue;
            ++entered;
            ASSERT_TRUE(std::isfinite(exit.entryT[i])) << "a closed shell is left behind every entry, pixel " << i;
            EXPECT_GT(exit.entryT[i], entry.entryT[i]);
        }
        EXPECT_GT(entered, 0u);
    }
}

TEST(BoundaryShell, DuplicatedInterfaceFacesEndOneIntervalAndStartTheNext) {
    // Two unit cubes side by side along x that do not share their interface: each has its own
    // face there (as coupled solid and fluid meshes do), a back face of the first and a front
    // face of the second at x = 1.
    mesh::Mesh mesh;
    for (int cube = 0; cube < 2; ++cube)
        for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 2; ++x) mesh.points.push_back({double(cube + x), double(y), double(z)});
    for (int cube = 0; cube < 2; ++cube) {
        const uint32_t o = 8 * cube;
        auto p = [o](int x, int y, int z) { return o + uint32_t(x + 2 * y + 4 * z); };
        // Outward-facing quads (the owner is the cube, no neighbour).
        const uint32_t faces[6][4] = {{p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0)},
                                      {p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1)},
                                      {p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1)},
                                      {p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0)},
                                      {p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0)},
                                      {p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1)}};
        for (const auto& f : faces) mesh.addFace(f, 4, cube, mesh::kNoCell);
    }
    mesh.cellCount = 2;
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, 1000);
    ASSERT_EQ(bricked.bricks.size(), 1u);
    const BoundaryShell shell = makeBoundaryShell(bricked.bricks[0]);
    // A ray along +x through both cubes.
    scene::Camera c;
    c.position = {-3.0f, 0.5f, 0.5f};
    c.focal_point = {1.0f, 0.5f, 0.5f};
    c.projection = scene::Projection::Orthographic;
    c.parallel_scale = 0.05f;
    const scene::PackedCamera packed = c.packed(1, 1);
    std::vector<float> tMin{0.0f};
    std::vector<float> entries, exits;
    for (int layer = 0; layer < 3; ++layer) {
        const RaySetupLayer entry = referenceRaySetup(shell.entry, packed, 1, 1, tMin);
        if (!std::isfinite(entry.entryT[0])) break;
        const RaySetupLayer exit = referenceRaySetup(shell.exit, packed, 1, 1, exitStart(entry.entryT));
        entries.push_back(entry.entryT[0]);
        exits.push_back(exit.entryT[0]);
        tMin[0] = nextEntryStart(exit.entryT[0]);
    }
    ASSERT_EQ(entries.size(), 2u) << "two intervals: one per cube";
    EXPECT_NEAR(entries[0], 3.0f, 1e-5f);
    EXPECT_NEAR(exits[0], 4.0f, 1e-5f);
    EXPECT_NEAR(entries[1], 4.0f, 1e-5f);
    EXPECT_NEAR(exits[1], 5.0f, 1e-5f);
}

}  // namespace
}  // namespace facetray::volume
