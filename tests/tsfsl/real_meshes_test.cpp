// TSFSL, bricks and statistics on the shared OpenFOAM case and on every generator.
#include <string>

#include <gtest/gtest.h>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/bricks/submesh.h"
#include "mesh/generators/generate.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh/stats/mesh_statistics.h"
#include "tsfsl/tsfsl_checks.h"

namespace facetray::tsfsl_test {
namespace {
using namespace mesh;

void expectConsistentWholeAndBricked(const Mesh& m, uint32_t maxCellsPerBrick) {
    const CellFaces cellFaces = CellFaces::build(m);
    const tsfsl::FaceSequences sequences = tsfsl::buildFaceSequences(m, cellFaces);
    expectConsistentTsfsl(m, sequences, tsfsl::packTsfsl(m, sequences, cellFaces));

    const bricks::BrickedMesh bricked = bricks::buildBricks(m, maxCellsPerBrick);
    EXPECT_GT(bricked.bricks.size(), 1u);
    for (const bricks::Brick& b : bricked.bricks) {
        EXPECT_LE(b.globalCells.size(), maxCellsPerBrick);
        const bricks::Submesh sub = bricks::extractSubmesh(m, cellFaces, b.globalCells);
        expectConsistentTsfsl(sub.mesh, tsfsl::buildFaceSequences(sub.mesh, CellFaces::build(sub.mesh)), b.tsfsl);
    }
}

const Mesh& hotRoomDual() {
    static const Mesh mesh = readOpenFoamCase(std::string(FACETRAY_SHARED_DATA_DIR) + "/hotRoomDual");
    return mesh;
}

TEST(RealMeshes, HotRoomDualTraversalMatchesTheMeshModel) { expectConsistentWholeAndBricked(hotRoomDual(), 4000); }

TEST(RealMeshes, HotRoomDualStatisticsAgreeWithCheckMeshAndMeetTheMemoryTarget) {
    const Mesh& m = hotRoomDual();
    const stats::MeshStatistics s = stats::computeStatistics(m, bricks::buildBricks(m));
    // data/README.md: checkMesh's counts.
    EXPECT_EQ(s.cells, 10547u);
    EXPECT_EQ(s.faces, 73577u);
    EXPECT_EQ(s.boundaryFaces, 73577u - 68915u);
    EXPECT_EQ(s.points, 63281u);
    EXPECT_EQ(s.cellTypes[static_cast<size_t>(CellType::Polyhedron)], 10547u);
    EXPECT_EQ(s.maxFacesPerCell, 23u);
    EXPECT_EQ(s.maxVerticesPerFace, 11u);
    EXPECT_EQ(s.bricks, 1u);
    EXPECT_LE(s.bytesPerTetEquivalent, 7.0) << "DESIGN.md: at most 7 bytes per tetrahedron equivalent";
    ::testing::Test::RecordProperty("bytes_per_tet_equivalent", std::to_string(s.bytesPerTetEquivalent));
    ::testing::Test::RecordProperty("tet_equivalent", std::to_string(s.tetEquivalent));
}

class Generators : public ::testing::TestWithParam<const char*> {};

TEST_P(Generators, TraversalMatchesTheMeshModel) {
    const Mesh m = generateMesh(GetParam());
    expectConsistentWholeAndBricked(m, m.cellCount / 3);
}

INSTANTIATE_TEST_SUITE_P(Specs, Generators,
                         ::testing::Values("gen:hexbox?nx=8&ny=7&nz=6", "gen:mixed?nx=6&ny=6&nz=6",
                                           "gen:poly?cells=1500"));

}  // namespace
}  // namespace facetray::tsfsl_test
