// Cutting a mesh into per-rank parts (mesh/bricks/rank_partition.h, parallel/rank_part.h):
// the rank boxes tile the kD root box, every cell is owned by exactly one rank and the owned
// cells balance; and rendering every part on its own (the plain C++ reference renderer) and
// compositing the parts with "over" in the rank tree's view order gives the image of the
// whole mesh, boundary included (a part's cut faces are no mesh boundary).
#include <algorithm>

#include <gtest/gtest.h>

#include "mesh/bricks/rank_partition.h"
#include "mesh/generators/generate.h"
#include "parallel/over_compositing.h"
#include "parallel/rank_part.h"
#include "ray_setup/ray_setup_support.h"
#include "unstructured/unstructured_support.h"
#include "volume/unstructured_reference.h"

namespace facetray::parallel {
namespace {

constexpr uint32_t kSize = 40;
constexpr uint32_t kCellsPerBrick = 300;

double volume(const mesh::Bounds& box) {
    const glm::dvec3 e = box.extent();
    return e.x * e.y * e.z;
}

double overlapVolume(const mesh::Bounds& a, const mesh::Bounds& b) {
    double v = 1.0;
    for (int i = 0; i < 3; ++i) v *= std::max(0.0, std::min(a.hi[i], b.hi[i]) - std::max(a.lo[i], b.lo[i]));
    return v;
}

TEST(RankPartition, RankBoxesTileTheRootAndOwnedCellsBalance) {
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=3000&seed=4");
    const std::vector<mesh::Bounds> boxes = mesh::bricks::cellBounds(mesh);
    const mesh::Bounds root = mesh::bricks::kdRootBox(mesh);
    for (uint32_t ranks : {1u, 2u, 3u, 4u, 7u}) {
        const mesh::bricks::RankPartition p = mesh::bricks::partitionForRanks(boxes, root, ranks);
        ASSERT_EQ(p.tree.leafCount(), ranks);
        double total = 0.0;
        for (uint32_t r = 0; r < ranks; ++r) {
            total += volume(p.tree.leafBox(r));
            for (uint32_t s = r + 1; s < ranks; ++s)
                EXPECT_LT(overlapVolume(p.tree.leafBox(r), p.tree.leafBox(s)), 1e-12) << ranks << " ranks: " << r << ", " << s;
            const double ideal = double(mesh.cellCount) / ranks;
            EXPECT_LE(std::abs(double(p.ownedCells[r]) - ideal), 0.02 * ideal + 2) << ranks << " ranks, rank " << r;
        }
        EXPECT_NEAR(total, volume(root), 1e-9 * volume(root)) << ranks;
        for (uint32_t c = 0; c < mesh.cellCount; ++c) {
            int owners = 0;
            for (uint32_t r = 0; r < ranks; ++r) owners += mesh::bricks::centreInside(boxes[c].center(), p.tree.leafBox(r));
            ASSERT_EQ(owners, 1) << ranks << " ranks, cell " << c;
        }
    }
}

// The mesh's x coordinate as point data, with the mesh boundary drawn as silhouettes.
job::MeshScene pointFieldScene(const mesh::Mesh& mesh) {
    job::MeshScene scene{mesh, {}};
    mesh::FieldData x{{"x", mesh::FieldLocation::Point, 1}, "0", {}};
    for (const glm::dvec3& p : mesh.points) x.values.push_back(float(p.x));
    scene.field.point = std::move(x);
    return scene;
}

volume::AccumulationImage renderReference(const mesh::bricks::BrickedMesh& bricked, const std::vector<float>& values,
                                          const unstructured_test::FrameSetup& setup) {
    const auto brickValues = volume::gatherBrickValues(bricked, values, mesh::FieldLocation::Point);
    return volume::renderUnstructuredReference(bricked, brickValues, setup.frame, setup.table,
                                               {volume::SamplingMode::Linear, 0.0f}, 8, 2)
        .accumulation;
}

TEST(RankParts, PartsRenderedAloneAndCompositedInViewOrderGiveTheWholeMesh) {
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=1500&seed=2");
    const mesh::Bounds box = mesh::meshBounds(mesh);
    volume::MarchSettings settings;
    settings.step = 0.02f;
    settings.boundary = volume::BoundaryStyle::Silhouette;
    settings.boundary_opacity = 0.5f;
    const auto transfer = unstructured_test::rampTransfer(0.3f, 0.2f, float(box.lo.x), float(box.hi.x));
    for (scene::Projection projection : {scene::Projection::Perspective, scene::Projection::Orthographic}) {
        const scene::Camera camera = ray_setup_test::viewOf(box, glm::vec3(0.5f, 0.4f, 1.0f), projection);
        const auto setup = unstructured_test::makeFrame(camera, transfer, settings, kSize);
        const job::MeshScene whole = pointFieldScene(mesh);
        const volume::AccumulationImage expected =
            renderReference(mesh::bricks::buildBricks(mesh, kCellsPerBrick), whole.field.point->values, setup);
        for (uint32_t ranks : {2u, 3u}) {
            std::vector<volume::AccumulationImage> images;
            mesh::bricks::KdTree rankTree;
            for (uint32_t rank = 0; rank < ranks; ++rank) {
                RankPart part = cutRankPart(pointFieldScene(mesh), rank, ranks, kCellsPerBrick);
                EXPECT_EQ(part.defaultStep, job::defaultUnstructuredStep(mesh));
                EXPECT_LT(part.partCells, mesh.cellCount);
                images.push_back(renderReference(part.bricked, part.field.point->values, setup));
                rankTree = std::move(part.rankTree);
            }
            const std::vector<uint32_t> order = volume::brickOrder(rankTree, setup.frame.camera);
            volume::AccumulationImage composite = images[order.back()];
            for (size_t k = order.size() - 1; k-- > 0;)
                compositeOver(&images[order[k]].pixels[0].x, &composite.pixels[0].x, composite.pixels.size());
            double worst = 0.0, covered = 0.0;
            for (size_t i = 0; i < expected.pixels.size(); ++i) {
                covered += expected.pixels[i].a > 0.05f;
                for (int c = 0; c < 4; ++c)
                    worst = std::max(worst, double(std::abs(composite.pixels[i][c] - expected.pixels[i][c])));
            }
            EXPECT_GT(covered, kSize * kSize / 4);
            EXPECT_LT(worst, 1e-4) << ranks << " ranks";
        }
    }
}

}  // namespace
}  // namespace facetray::parallel
