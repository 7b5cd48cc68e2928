// Mesh statistics for `facetray info --json`, checked against counts worked out by hand.
#include <gtest/gtest.h>

#include "mesh/stats/mesh_statistics.h"
#include "tsfsl/test_meshes.h"

namespace facetray::tsfsl_test {
namespace {
using namespace mesh;
using namespace mesh::stats;

TEST(Statistics, FaceTrianglesFollowTheRendererSplit) {
    EXPECT_EQ(faceTriangles(3), 1u);
    EXPECT_EQ(faceTriangles(4), 2u);
    EXPECT_EQ(faceTriangles(5), 5u);
    EXPECT_EQ(faceTriangles(11), 11u);
}

TEST(Statistics, SingleTet) {
    const Mesh m = meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}});
    const MeshStatistics s = computeStatistics(m, bricks::buildBricks(m));
    EXPECT_EQ(s.cells, 1u);
    EXPECT_EQ(s.faces, 4u);
    EXPECT_EQ(s.boundaryFaces, 4u);
    EXPECT_EQ(s.points, 4u);
    EXPECT_EQ(s.cellTypes[static_cast<size_t>(CellType::Tet)], 1u);
    EXPECT_EQ(s.maxFacesPerCell, 4u);
    EXPECT_EQ(s.maxVerticesPerFace, 3u);
    EXPECT_EQ(s.tetEquivalent, 4u);  // four boundary triangles, one tetrahedron each
    EXPECT_EQ(s.bricks, 1u);
    // 4 faces x (header + 3 indices) + terminator + cell index = 18 words; 4 float3 vertices;
    // 4 boundary entries.
    EXPECT_EQ(s.tsfslBytes, 18u * 4 + 4u * 12 + 4u * 4);
    EXPECT_DOUBLE_EQ(s.bytesPerCell, 136.0);
    EXPECT_DOUBLE_EQ(s.bytesPerTetEquivalent, 34.0);
    // Beside it the neighbour table: four vertices and four neighbours.
    EXPECT_EQ(s.tetrahedronTableBytes, 8u * 4);
}

TEST(Statistics, HexBlock) {
    const Mesh m = hexBlock(2, 2, 2, 0.1);
    const MeshStatistics s = computeStatistics(m, bricks::buildBricks(m));
    EXPECT_EQ(s.cells, 8u);
    EXPECT_EQ(s.faces, 36u);
    EXPECT_EQ(s.boundaryFaces, 24u);
    EXPECT_EQ(s.points, 27u);
    EXPECT_EQ(s.cellTypes[static_cast<size_t>(CellType::Hex)], 8u);
    EXPECT_EQ(s.tetEquivalent, 12u * 2 * 2 + 24u * 2);
    // 36 faces x 5 words + 8 x 2; 27 vertices; 24 boundary entries.
    EXPECT_EQ(s.tsfslBytes, (36u * 5 + 16u) * 4 + 27u * 12 + 24u * 4);
    EXPECT_EQ(s.tetrahedronTableBytes, 0u) << "hexahedra have no neighbour table";
}

TEST(Statistics, FannedFacesCountOneTrianglePerEdgeAndStoreACentroid) {
    const Mesh m = prismStack(7, 4);
    const MeshStatistics s = computeStatistics(m, bricks::buildBricks(m));
    EXPECT_EQ(s.cellTypes[static_cast<size_t>(CellType::Polyhedron)], 4u);
    EXPECT_EQ(s.maxVerticesPerFace, 7u);
    EXPECT_EQ(s.maxFacesPerCell, 9u);
    EXPECT_EQ(s.tetEquivalent, 3u * 7 * 2 + 2u * 7 + 28u * 2);
    // 5 heptagons x (1 + 2 + 7) + 28 quads x 5 + 4 x 2 words; 35 points + 5 centroids;
    // 30 boundary entries.
    EXPECT_EQ(s.tsfslBytes, (5u * 10 + 28u * 5 + 8u) * 4 + 40u * 12 + 30u * 4);
}

}  // namespace
}  // namespace facetray::tsfsl_test
