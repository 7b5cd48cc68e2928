#include <gtest/gtest.h>

#include "mesh/cell_types.h"
#include "mesh/generators/generate.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

TEST(CellTypes, Names) {
    EXPECT_EQ(cellTypeName(CellType::Tet), "tet");
    EXPECT_EQ(cellTypeName(CellType::Pyramid), "pyramid");
    EXPECT_EQ(cellTypeName(CellType::Prism), "prism");
    EXPECT_EQ(cellTypeName(CellType::Hex), "hex");
    EXPECT_EQ(cellTypeName(CellType::Polyhedron), "polyhedron");
}

TEST(CellTypes, HexBoxIsAllHexahedra) {
    const Mesh m = generateMesh("gen:hexbox?nx=3&ny=4&nz=5");
    const auto counts = countCellTypes(m);
    EXPECT_EQ(counts[size_t(CellType::Hex)], 60u);
    EXPECT_EQ(counts[size_t(CellType::Polyhedron)], 0u);
    EXPECT_EQ(maxFacesPerCell(m), 6u);
    EXPECT_EQ(maxVerticesPerFace(m), 4u);
}

TEST(CellTypes, MixedHasEveryStandardType) {
    // nx = 8: hexes at i < 2, pyramid hexes at i = 2, 3, prisms / tets at i >= 4 (z below / above 4).
    const Mesh m = generateMesh("gen:mixed?nx=8&ny=3&nz=8");
    const auto counts = countCellTypes(m);
    EXPECT_EQ(counts[size_t(CellType::Hex)], 2u * 3 * 8);
    EXPECT_EQ(counts[size_t(CellType::Prism)], 2u * 4 * 3 * 4);
    // Pyramid hexes at i = 3 touch tets (i = 4, z >= 4) through their +x face: 2 tets there instead of a pyramid.
    EXPECT_EQ(counts[size_t(CellType::Pyramid)], 6u * 2 * 3 * 8 - 3 * 4);
    EXPECT_EQ(counts[size_t(CellType::Tet)], 6u * 4 * 3 * 4 + 2 * 3 * 4);
    EXPECT_EQ(counts[size_t(CellType::Polyhedron)], 0u);
    EXPECT_EQ(maxVerticesPerFace(m), 4u);
}

TEST(CellTypes, AHexWithAFaceSplitInTwoIsAPolyhedron) {
    // One cube whose top is two triangles: 7 faces.
    Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const std::vector<std::vector<uint32_t>> faces = {{0, 3, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    for (const auto& f : faces) m.addFace(f.data(), uint32_t(f.size()), 0, kNoCell);
    m.cellCount = 1;
    EXPECT_EQ(classifyCell(m, CellFaces::build(m), 0), CellType::Polyhedron);
    EXPECT_EQ(maxFacesPerCell(m), 7u);
}

TEST(CellTypes, HotRoomDualIsAllPolyhedra) {
    const Mesh m = readOpenFoamCase(testing::hotRoomDual());
    const auto counts = countCellTypes(m);
    EXPECT_EQ(counts[size_t(CellType::Polyhedron)], 10547u);
    EXPECT_EQ(maxFacesPerCell(m), 23u);
    EXPECT_EQ(maxVerticesPerFace(m), 11u);
}

}  // namespace
}  // namespace facetray::mesh
