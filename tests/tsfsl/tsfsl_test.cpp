// Face sequence generation, packed layout and traversal on hand-built meshes.
#include <gtest/gtest.h>

#include "mesh/tsfsl/face_sequences.h"
#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/packed.h"
#include "mesh/tsfsl/traversal.h"
#include "tsfsl/test_meshes.h"
#include "tsfsl/tsfsl_checks.h"

namespace facetray::tsfsl_test {
namespace {
using namespace mesh;
using namespace mesh::tsfsl;

struct Built {
    FaceSequences sequences;
    PackedTsfsl packed;
};

Built buildAndCheck(const Mesh& m) {
    const CellFaces cellFaces = CellFaces::build(m);
    Built b{buildFaceSequences(m, cellFaces), {}};
    b.packed = packTsfsl(m, b.sequences, cellFaces);
    expectConsistentTsfsl(m, b.sequences, b.packed);
    return b;
}

TEST(Tsfsl, SingleTetIsOneSequenceOfItsFourBoundaryFaces) {
    const Mesh m = meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}});
    const Built b = buildAndCheck(m);
    EXPECT_EQ(b.sequences.count(0), 4u);
    EXPECT_EQ(b.sequences.emptyAfterFirstPhase, 0u);
    // Four headers with three indices each, the terminator and the cell index.
    ASSERT_EQ(b.packed.words.size(), 4u * 4u + 2u);
    for (uint32_t face = 0; face < 4; ++face) {
        const uint32_t header = b.packed.words[4 * face];
        EXPECT_EQ(linkOf(header), kNoLink);
        EXPECT_EQ(sizeOf(header), 3u);
        EXPECT_EQ(isLast(header), face == 3);
    }
    // No face lies behind the cell: the terminator leads back to the first face, in front.
    EXPECT_EQ(b.packed.words[16], encodeTerminator(0, true));
    EXPECT_EQ(b.packed.words[17], 0u);
}

TEST(Tsfsl, TwoTetsShareOneFaceThatLinksThemBothWays) {
    const Mesh m = meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}, {{0, 1, 2, 3}, {1, 2, 3, 4}});
    const Built b = buildAndCheck(m);
    EXPECT_EQ(b.sequences.count(0) + b.sequences.count(1), 7u);
    EXPECT_EQ(countStoredLinks(b.packed), 1u + 2u);
}

TEST(Tsfsl, HexBlockKeepsMeshOrientationWhereNoCellIsEmpty) {
    const Mesh m = hexBlock(2, 2, 2, 0.1);
    const Built b = buildAndCheck(m);
    EXPECT_EQ(b.sequences.emptyAfterFirstPhase, 0u);
    for (uint32_t f = 0; f < m.faceCount(); ++f) EXPECT_EQ(b.sequences.reversed[f], m.isBoundaryFace(f) ? 1 : 0);
}

TEST(Tsfsl, EveryFaceOrientedAwayFromOneCellIsRepaired) {
    Mesh m = hexBlock(3, 3, 3, 0.2);
    const int32_t centre = 13;
    flipFaces(m, [&](uint32_t f) { return m.neighbour[f] == centre; });
    const Built b = buildAndCheck(m);
    EXPECT_EQ(b.sequences.emptyAfterFirstPhase, 1u);
    EXPECT_EQ(b.sequences.count(centre), 1u);
}

TEST(Tsfsl, CheckerboardOrientationEmptiesHalfTheCellsAndAllAreRepaired) {
    Mesh m = hexBlock(6, 6, 6, 0.15, 7);
    // Every face points out of the "black" cells, so inner black cells face nothing.
    auto black = [](int32_t c) { return ((c % 6) + (c / 6 % 6) + (c / 36)) % 2 == 0; };
    flipFaces(m, [&](uint32_t f) { return black(m.neighbour[f]); });
    const Built b = buildAndCheck(m);
    EXPECT_EQ(b.sequences.emptyAfterFirstPhase, 32u);  // the 4x4x4 inner cells, half of them black
}

TEST(Tsfsl, TetsWithFacesTurnedAwayFromEveryFifthCellAreRepaired) {
    Mesh m = tetBlock(4, 4, 4, 0.3, 3);
    flipFaces(m, [&](uint32_t f) { return m.neighbour[f] % 5 == 0; });
    const Built b = buildAndCheck(m);
    EXPECT_GT(b.sequences.emptyAfterFirstPhase, 20u);
}

TEST(Tsfsl, TetsFacingIncreasingXAreConsistent) {
    Mesh m = tetBlock(4, 4, 4, 0.3, 3);
    const std::vector<glm::dvec3> centres = cellVertexAverages(m);
    flipFaces(m, [&](uint32_t f) { return centres[m.neighbour[f]].x < centres[m.owner[f]].x; });
    buildAndCheck(m);
}

TEST(Tsfsl, StoredOrientationPointsIntoTheCellInFront) {
    Mesh m = hexBlock(6, 6, 6, 0.15, 7);
    auto black = [](int32_t c) { return ((c % 6) + (c / 6 % 6) + (c / 36)) % 2 == 0; };
    flipFaces(m, [&](uint32_t f) { return black(m.neighbour[f]); });
    const Built b = buildAndCheck(m);
    const std::vector<glm::dvec3> centres = cellVertexAverages(m);
    for (uint32_t f = 0; f < m.faceCount(); ++f) {
        const tsfsl::FaceGeometry g = faceGeometry(b.packed.words, b.packed.faceAddress[f]);
        auto at = [&](uint32_t i) { return m.points[g.ring[i]]; };
        const glm::dvec3 normal = glm::cross(at(2) - at(0), at(3) - at(1));
        const glm::dvec3 centre = 0.25 * (at(0) + at(1) + at(2) + at(3));
        EXPECT_GT(glm::dot(normal, centres[b.sequences.frontCell[f]] - centre), 0.0) << "face " << f;
    }
}

TEST(Tsfsl, NonConvexAgglomeratedCells) {
    const Mesh block = hexBlock(4, 4, 2, 0.1, 5);
    // L-shaped groups of three hexes plus single hexes in the gaps.
    std::vector<uint32_t> group(block.cellCount);
    uint32_t next = 0;
    std::vector<int64_t> assigned(block.cellCount, -1);
    for (uint32_t c = 0; c < block.cellCount; ++c) {
        if (assigned[c] >= 0) continue;
        assigned[c] = next;
        const uint32_t i = c % 4, j = c / 4 % 4;
        if (i + 1 < 4 && j + 1 < 4 && assigned[c + 1] < 0 && assigned[c + 4] < 0) {
            assigned[c + 1] = next;
            assigned[c + 4] = next;
        }
        ++next;
    }
    for (uint32_t c = 0; c < block.cellCount; ++c) group[c] = static_cast<uint32_t>(assigned[c]);
    const Mesh m = agglomerate(block, group);
    ASSERT_LT(m.cellCount, block.cellCount);
    buildAndCheck(m);
}

TEST(Tsfsl, AgglomeratedTetsWithFacesTurnedAwayFromCheckerboardCells) {
    Mesh tets = tetBlock(4, 4, 4, 0.25, 11);
    std::vector<uint32_t> group(tets.cellCount);
    for (uint32_t c = 0; c < tets.cellCount; ++c) group[c] = c / 6;  // one polyhedron per jittered cube
    Mesh m = agglomerate(tets, group);
    auto black = [](int32_t c) { return ((c % 4) + (c / 4 % 4) + (c / 16)) % 2 == 0; };
    flipFaces(m, [&](uint32_t f) { return black(m.neighbour[f]); });
    const Built b = buildAndCheck(m);
    EXPECT_EQ(b.sequences.emptyAfterFirstPhase, 4u);  // the black half of the 2x2x2 inner cells
}

TEST(Tsfsl, FanFacesStoreCentroidAndRadius) {
    const Mesh m = prismStack(7, 4);
    const Built b = buildAndCheck(m);
    // Five 7-gons (three shared between layers) become fans with their own centroid vertex.
    EXPECT_EQ(b.packed.centroidCount, 5u);
    EXPECT_EQ(b.packed.vertexCount(), m.points.size() + 5u);
    const tsfsl::FaceGeometry g = faceGeometry(b.packed.words, b.packed.faceAddress[1]);
    EXPECT_TRUE(g.fan);
    EXPECT_EQ(g.ring.size(), 7u);
    EXPECT_EQ(sizeOf(b.packed.words[b.packed.faceAddress[1]]), 9u);
}

TEST(Tsfsl, TetrahedraAreRecognisedAndNothingElse) {
    const PackedTsfsl tets = buildAndCheck(tetBlock(3, 3, 3, 0.2, 4)).packed;
    EXPECT_TRUE(everyCellIsTetrahedron(tets.words, tets.cellAddress));
    const PackedTsfsl hexes = buildAndCheck(hexBlock(2, 2, 2)).packed;
    EXPECT_FALSE(everyCellIsTetrahedron(hexes.words, hexes.cellAddress));
    // Two tetrahedra of one cube merged: six triangles.
    Mesh block = tetBlock(1, 1, 1);
    const PackedTsfsl merged = buildAndCheck(agglomerate(block, {0, 0, 1, 2, 3, 4})).packed;
    EXPECT_FALSE(everyCellIsTetrahedron(merged.words, merged.cellAddress));
    // Four triangles naming a fifth vertex are not a tetrahedron (nor a closed cell).
    PackedTsfsl single = buildAndCheck(meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}})).packed;
    ASSERT_TRUE(everyCellIsTetrahedron(single.words, single.cellAddress));
    single.words[single.faceAddress[1] + 1] = 7;
    EXPECT_FALSE(everyCellIsTetrahedron(single.words, single.cellAddress));
}

TEST(Tsfsl, FaceTooLargeForTheSizeFieldIsAClearError) {
    const Mesh m = prismStack(kMaxFanRing + 1, 1);
    try {
        buildTsfsl(m);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("face 0 has 62 vertices"), std::string::npos) << e.what();
    }
}

TEST(Tsfsl, CellWithoutFacesIsAClearError) {
    Mesh m = meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}});
    m.cellCount = 2;
    try {
        buildTsfsl(m);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cell 1"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace facetray::tsfsl_test
