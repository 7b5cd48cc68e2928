// The neighbour table of bricks of tetrahedra (mesh/tsfsl/tetrahedron_table.h) against the
// TSFSL arrays it is made from: every cell's vertices, and across each face the cell that
// shares it or, where none of the brick does, that very face.
#include <algorithm>
#include <array>
#include <set>

#include <gtest/gtest.h>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/packed.h"
#include "mesh/tsfsl/tetrahedron_table.h"
#include "mesh/tsfsl/traversal.h"
#include "tsfsl/test_meshes.h"

namespace facetray::tsfsl_test {
namespace {
using namespace mesh::tsfsl;

std::set<uint32_t> faceVertices(const PackedTsfsl& tsfsl, uint32_t address) {
    const FaceGeometry face = faceGeometry(tsfsl.words, address);
    return {face.ring.begin(), face.ring.end()};
}

std::set<uint32_t> cellVertices(std::span<const uint32_t> table, uint32_t cell) {
    return {table.begin() + cell * kTetrahedronTableWords, table.begin() + cell * kTetrahedronTableWords + 4};
}

// The table of one array, checked cell by cell; returns how many faces it found on the boundary.
size_t expectTableOf(const PackedTsfsl& tsfsl) {
    const std::vector<uint32_t> table = tetrahedronTable(tsfsl.words, tsfsl.cellAddress);
    const uint32_t cells = uint32_t(tsfsl.cellAddress.size());
    EXPECT_EQ(table.size(), size_t(cells) * kTetrahedronTableWords);
    size_t boundaryFaces = 0;
    for (uint32_t c = 0; c < cells && !::testing::Test::HasFailure(); ++c) {
        EXPECT_EQ(cellIndexOf(tsfsl.words, {tsfsl.cellAddress[c], true}), c) << "cell indices follow cellAddress";
        std::set<uint32_t> fromFaces;
        for (const FaceRef& face : facesOfCell(tsfsl.words, {tsfsl.cellAddress[c], true})) {
            const std::set<uint32_t> v = faceVertices(tsfsl, face.address);
            fromFaces.insert(v.begin(), v.end());
        }
        const std::set<uint32_t> vertices = cellVertices(table, c);
        EXPECT_EQ(vertices, fromFaces) << "cell " << c;
        for (uint32_t k = 0; k < 4; ++k) {
            const uint32_t opposite = table[c * kTetrahedronTableWords + k];
            std::set<uint32_t> face = vertices;
            face.erase(opposite);
            const uint32_t across = table[c * kTetrahedronTableWords + 4 + k];
            EXPECT_EQ(acrossFace(table, c, opposite), across);
            const std::array<uint32_t, 3> f{*face.begin(), *std::next(face.begin()), *face.rbegin()};
            EXPECT_EQ(vertexOppositeFace(table, c, f[2], f[0], f[1]), opposite);
            if ((across & kAcrossBoundaryBit) != 0u) {
                ++boundaryFaces;
                const uint32_t address = linkOf(across);
                EXPECT_TRUE(flagOf(across)) << "a face with no cell behind is in its cell's own sequence";
                EXPECT_EQ(faceVertices(tsfsl, address), face) << "cell " << c << ", face " << k;
                EXPECT_FALSE(stepAcross(tsfsl.words, {address, true})) << "cell " << c << ", face " << k;
            } else {
                if (across >= cells || across == c) {
                    ADD_FAILURE() << "cell " << c << ", face " << k << ": across " << across << " of " << cells
                                  << " cells";
                    continue;
                }
                std::set<uint32_t> shared;
                const std::set<uint32_t> neighbour = cellVertices(table, across);
                std::set_intersection(vertices.begin(), vertices.end(), neighbour.begin(), neighbour.end(),
                                      std::inserter(shared, shared.begin()));
                EXPECT_EQ(shared, face) << "cell " << c << " and " << across << " share the face opposite " << opposite;
                const uint32_t back = vertexOppositeFace(table, across, f[0], f[1], f[2]);
                EXPECT_EQ(acrossFace(table, across, back), c) << "the neighbour's table leads back";
            }
        }
    }
    return boundaryFaces;
}

TEST(TetrahedronTable, NamesEveryCellsVerticesAndWhatLiesAcrossItsFaces) {
    const mesh::Mesh tets = tetBlock(3, 3, 3, 0.2, 4);
    // A 3 x 3 x 3 block of cubes in six tetrahedra each: two triangles per cube face outside.
    EXPECT_EQ(expectTableOf(buildTsfsl(tets)), size_t(6 * 9 * 2));
}

TEST(TetrahedronTable, FacesTowardsOtherBricksLieOnTheBoundaryOfEach) {
    const mesh::Mesh tets = tetBlock(4, 3, 3, 0.2, 5);
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(tets, 60);
    ASSERT_GT(bricked.bricks.size(), 2u);
    size_t boundaryFaces = 0;
    for (const mesh::bricks::Brick& brick : bricked.bricks) {
        EXPECT_TRUE(brick.tetrahedra);
        EXPECT_EQ(brick.tetrahedronTableBytes(), brick.tsfsl.cellAddress.size() * kTetrahedronTableWords * 4);
        boundaryFaces += expectTableOf(brick.tsfsl);
    }
    // Each face between two bricks counts in both.
    EXPECT_GT(boundaryFaces, size_t(2 * (4 * 3 + 4 * 3 + 3 * 3) * 2));
}

TEST(TetrahedronTable, OnlyBricksOfTetrahedraHaveOne) {
    const PackedTsfsl hexes = buildTsfsl(hexBlock(2, 2, 2));
    EXPECT_TRUE(tetrahedronTable(hexes.words, hexes.cellAddress).empty());
    const PackedTsfsl merged = buildTsfsl(agglomerate(tetBlock(1, 1, 1), {0, 0, 1, 2, 3, 4}));
    EXPECT_TRUE(tetrahedronTable(merged.words, merged.cellAddress).empty());
    const mesh::bricks::BrickedMesh hexBricks = mesh::bricks::buildBricks(hexBlock(2, 2, 2));
    EXPECT_FALSE(hexBricks.bricks[0].tetrahedra);
    EXPECT_EQ(hexBricks.bricks[0].tetrahedronTableBytes(), 0u);
}

}  // namespace
}  // namespace facetray::tsfsl_test
