// kD-tree bricks: limits, submesh membership, per-brick TSFSL, maps back to the mesh, the
// submesh boundary face list and front-to-back order.
#include <algorithm>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/bricks/submesh.h"
#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/traversal.h"
#include "tsfsl/test_meshes.h"
#include "tsfsl/tsfsl_checks.h"

namespace facetray::tsfsl_test {
namespace {
using namespace mesh;
using namespace mesh::bricks;
using namespace mesh::tsfsl;

bool boxesOverlap(const Bounds& a, const Bounds& b) {
    for (int i = 0; i < 3; ++i)
        if (a.hi[i] <= b.lo[i] || a.lo[i] >= b.hi[i]) return false;
    return true;
}

double volume(const Bounds& b) {
    const glm::dvec3 e = b.extent();
    return e.x * e.y * e.z;
}

class BricksTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        block_ = new Mesh(agglomerate(tetBlock(8, 8, 8, 0.25, 9), [] {
            std::vector<uint32_t> group(8 * 8 * 8 * 6);
            for (uint32_t c = 0; c < group.size(); ++c) group[c] = c / 3;  // half-cubes: non-convex polyhedra
            return group;
        }()));
        bricked_ = new BrickedMesh(buildBricks(*block_, 200));
    }
    static void TearDownTestSuite() {
        delete bricked_;
        delete block_;
    }
    static Mesh* block_;
    static BrickedMesh* bricked_;
};
Mesh* BricksTest::block_ = nullptr;
BrickedMesh* BricksTest::bricked_ = nullptr;

TEST_F(BricksTest, EveryBrickHoldsAtMostTheLimitAndExactlyTheCellsOverlappingIt) {
    const Mesh& m = *block_;
    ASSERT_GE(bricked_->bricks.size(), 8u);
    const std::vector<Bounds> boxes = cellBounds(m);
    std::vector<uint32_t> covered(m.cellCount, 0);
    double tiled = 0.0;
    for (const Brick& b : bricked_->bricks) {
        EXPECT_LE(b.globalCells.size(), 200u);
        tiled += volume(b.box);
        std::vector<uint32_t> expected;
        for (uint32_t c = 0; c < m.cellCount; ++c)
            if (boxesOverlap(boxes[c], b.box)) expected.push_back(c);
        EXPECT_EQ(b.globalCells, expected);
        double diameter = 0.0;
        for (uint32_t c : b.globalCells) {
            ++covered[c];
            diameter = std::max(diameter, glm::length(boxes[c].extent()));
        }
        EXPECT_DOUBLE_EQ(b.maxCellDiameter, diameter);
    }
    for (uint32_t c = 0; c < m.cellCount; ++c) EXPECT_GE(covered[c], 1u) << "cell " << c << " is in no brick";
    const Bounds root = bricked_->tree.nodes[0].box;
    EXPECT_NEAR(tiled, volume(root), 1e-9) << "leaf boxes must tile the root box";
    // The root holds the mesh with a margin, so that faces on the mesh bounds lie inside it.
    const Bounds mesh = meshBounds(m);
    for (int a = 0; a < 3; ++a) {
        EXPECT_LT(root.lo[a], mesh.lo[a]);
        EXPECT_GT(root.hi[a], mesh.hi[a]);
        EXPECT_LT(mesh.lo[a] - root.lo[a], 1e-3 * glm::length(mesh.extent()));
    }
    EXPECT_GT(bricked_->cellsStored(), m.cellCount) << "cells across brick walls are in both submeshes";
}

TEST_F(BricksTest, EachBrickHasAConsistentTsfslOfItsSubmesh) {
    const Mesh& m = *block_;
    const CellFaces cellFaces = CellFaces::build(m);
    for (const Brick& b : bricked_->bricks) {
        const Submesh sub = extractSubmesh(m, cellFaces, b.globalCells);
        const CellFaces localFaces = CellFaces::build(sub.mesh);
        const FaceSequences sequences = buildFaceSequences(sub.mesh, localFaces);
        expectConsistentTsfsl(sub.mesh, sequences, b.tsfsl);
        EXPECT_EQ(b.tsfsl.words, packTsfsl(sub.mesh, sequences, localFaces).words);
    }
}

TEST_F(BricksTest, LocalIndicesMapBackToTheMesh) {
    const Mesh& m = *block_;
    const CellFaces cellFaces = CellFaces::build(m);
    for (const Brick& b : bricked_->bricks) {
        ASSERT_EQ(b.tsfsl.pointCount, b.globalPoints.size());
        for (uint32_t v = 0; v < b.tsfsl.pointCount; ++v)
            for (int i = 0; i < 3; ++i)
                EXPECT_EQ(b.tsfsl.vertices[3 * v + i], static_cast<float>(m.points[b.globalPoints[v]][i]));
        std::map<uint32_t, uint32_t> localFaceAt;
        for (uint32_t f = 0; f < b.globalFaces.size(); ++f) localFaceAt[b.tsfsl.faceAddress[f]] = f;
        for (uint32_t local = 0; local < b.globalCells.size(); ++local) {
            const uint32_t global = b.globalCells[local];
            std::set<uint32_t> expected(cellFaces.faces.begin() + cellFaces.offsets[global],
                                        cellFaces.faces.begin() + cellFaces.offsets[global + 1]);
            std::set<uint32_t> found;
            for (const FaceRef& r : facesOfCell(b.tsfsl.words, {b.tsfsl.cellAddress[local], true}))
                found.insert(b.globalFaces[localFaceAt.at(r.address)]);
            EXPECT_EQ(found, expected) << "brick cell " << local << " (mesh cell " << global << ")";
            // The face's vertices in the brick are the mesh face's points.
            for (const FaceRef& r : facesOfCell(b.tsfsl.words, {b.tsfsl.cellAddress[local], true})) {
                const uint32_t f = b.globalFaces[localFaceAt.at(r.address)];
                std::multiset<uint32_t> points;
                for (uint32_t v : faceGeometry(b.tsfsl.words, r.address).ring) points.insert(b.globalPoints[v]);
                EXPECT_EQ(points, std::multiset<uint32_t>(m.faceBegin(f), m.faceBegin(f) + m.faceSize(f)));
            }
        }
    }
}

TEST_F(BricksTest, BoundaryFaceListHoldsEveryFaceWhereARayCanEnter) {
    const Mesh& m = *block_;
    for (const Brick& b : bricked_->bricks) {
        std::set<uint32_t> inBrick(b.globalCells.begin(), b.globalCells.end());
        std::map<uint32_t, uint32_t> localFaceAt;
        for (uint32_t f = 0; f < b.globalFaces.size(); ++f) localFaceAt[b.tsfsl.faceAddress[f]] = f;
        size_t expectedCount = 0;
        for (uint32_t f : b.globalFaces) {
            const bool open = m.isBoundaryFace(f) || !inBrick.count(m.owner[f]) || !inBrick.count(m.neighbour[f]);
            expectedCount += open ? 1 : 0;
        }
        EXPECT_EQ(b.boundaryFaces.size(), expectedCount);
        for (uint32_t entry : b.boundaryFaces) {
            const FaceRef start{linkOf(entry), flagOf(entry)};
            const uint32_t f = b.globalFaces[localFaceAt.at(start.address)];
            EXPECT_EQ(onMeshBoundary(entry), m.isBoundaryFace(f));
            const uint32_t cell = b.globalCells[cellIndexOf(b.tsfsl.words, start)];
            EXPECT_TRUE(static_cast<int32_t>(cell) == m.owner[f] || static_cast<int32_t>(cell) == m.neighbour[f]);
            EXPECT_FALSE(stepAcross(b.tsfsl.words, start).has_value()) << "nothing lies behind an entry face";
        }
    }
}

// Where a ray enters each brick box it passes through (slab test), or nothing.
std::vector<std::pair<double, uint32_t>> bricksAlongRay(const BrickedMesh& bm, const glm::dvec3& origin,
                                                        const glm::dvec3& direction) {
    std::vector<std::pair<double, uint32_t>> hits;
    for (uint32_t i = 0; i < bm.bricks.size(); ++i) {
        const Bounds& box = bm.bricks[i].box;
        double t0 = 0.0, t1 = 1e300;
        for (int a = 0; a < 3; ++a) {
            const double inv = 1.0 / direction[a];
            double lo = (box.lo[a] - origin[a]) * inv, hi = (box.hi[a] - origin[a]) * inv;
            if (lo > hi) std::swap(lo, hi);
            t0 = std::max(t0, lo);
            t1 = std::min(t1, hi);
        }
        if (t1 > t0 + 1e-9) hits.emplace_back(t0, i);
    }
    std::sort(hits.begin(), hits.end());
    return hits;
}

void expectOrderAlongRay(const std::vector<uint32_t>& order, const std::vector<std::pair<double, uint32_t>>& hits) {
    std::vector<size_t> position(order.size());
    for (size_t i = 0; i < order.size(); ++i) position[order[i]] = i;
    for (size_t k = 1; k < hits.size(); ++k)
        EXPECT_LT(position[hits[k - 1].second], position[hits[k].second])
            << "brick " << hits[k - 1].second << " is hit before brick " << hits[k].second;
}

TEST_F(BricksTest, FrontToBackOrderMatchesTheOrderRaysMeetBricks) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Bounds all = meshBounds(*block_);
    for (int view = 0; view < 20; ++view) {
        const glm::dvec3 direction = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
        const std::vector<uint32_t> order = bricked_->tree.frontToBack(direction);
        ASSERT_EQ(order.size(), bricked_->bricks.size());
        for (int ray = 0; ray < 200; ++ray) {
            const glm::dvec3 target = all.center() + 0.5 * all.extent() * glm::dvec3(u(rng), u(rng), u(rng));
            expectOrderAlongRay(order, bricksAlongRay(*bricked_, target - 100.0 * direction, direction));
        }
    }
}

TEST_F(BricksTest, PerspectiveOrderMatchesTheOrderRaysFromTheEyeMeetBricks) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Bounds all = meshBounds(*block_);
    for (int view = 0; view < 20; ++view) {
        // Eyes inside the mesh box (half of them) and outside it.
        const double reach = view % 2 ? 0.4 : 3.0;
        const glm::dvec3 eye = all.center() + reach * all.extent() * glm::dvec3(u(rng), u(rng), u(rng));
        const std::vector<uint32_t> order = bricked_->tree.frontToBackFromEye(eye);
        ASSERT_EQ(order.size(), bricked_->bricks.size());
        for (int ray = 0; ray < 200; ++ray) {
            const glm::dvec3 target = all.center() + 0.5 * all.extent() * glm::dvec3(u(rng), u(rng), u(rng));
            expectOrderAlongRay(order, bricksAlongRay(*bricked_, eye, glm::normalize(target - eye)));
        }
    }
}

TEST(Bricks, SmallMeshIsOneBrickEqualToTheWholeMesh) {
    const Mesh m = hexBlock(3, 3, 3, 0.1);
    const BrickedMesh bm = buildBricks(m);
    ASSERT_EQ(bm.bricks.size(), 1u);
    EXPECT_EQ(bm.bricks[0].globalCells.size(), m.cellCount);
    // The same faces in another order: the same number of words.
    EXPECT_EQ(bm.bricks[0].tsfsl.words.size(), buildTsfsl(m).words.size());
    EXPECT_EQ(bm.bricks[0].boundaryFaces.size(), 54u);
    for (uint32_t entry : bm.bricks[0].boundaryFaces) EXPECT_TRUE(onMeshBoundary(entry));
    EXPECT_EQ(bm.tree.frontToBack({0, 0, 1}), std::vector<uint32_t>{0});
}

TEST(Bricks, AMeshOfTetrahedraOnlyGetsLargerBricksWhereNoLimitIsNamed) {
    const Mesh tets = tetBlock(2, 2, 2, 0.1), hexes = hexBlock(2, 2, 2, 0.1), prisms = prismStack(5, 3);
    EXPECT_EQ(automaticMaxCellsPerBrick(tets, CellFaces::build(tets)), kTetrahedralMaxCellsPerBrick);
    EXPECT_EQ(automaticMaxCellsPerBrick(hexes, CellFaces::build(hexes)), kDefaultMaxCellsPerBrick);
    EXPECT_EQ(automaticMaxCellsPerBrick(prisms, CellFaces::build(prisms)), kDefaultMaxCellsPerBrick);
    // 66,792 tetrahedra: several bricks of kDefaultMaxCellsPerBrick, one automatic brick.
    const Mesh many = tetBlock(22, 22, 23);
    ASSERT_GT(many.cellCount, kDefaultMaxCellsPerBrick);
    EXPECT_GT(buildBricks(many, kDefaultMaxCellsPerBrick).bricks.size(), 1u);
    EXPECT_EQ(buildBricks(many).bricks.size(), 1u);
}

TEST(Bricks, LimitBelowACellNeighbourhoodIsAClearError) {
    const Mesh m = hexBlock(4, 4, 4, 0.2);
    try {
        buildBricks(m, 2);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("brick limit of 2 cells is too small"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace facetray::tsfsl_test
