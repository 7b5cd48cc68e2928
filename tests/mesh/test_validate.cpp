#include <cmath>

#include <gtest/gtest.h>

#include "mesh/generators/generate.h"
#include "mesh/validate.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

using testing::errorOf;

Mesh box() {
    Mesh m = generateMesh("gen:hexbox?nx=2&ny=2&nz=2");
    m.sourceName = "box.test";
    return m;
}

// The mesh with face f's vertices replaced.
Mesh withFace(const Mesh& m, uint32_t f, std::vector<uint32_t> vertices) {
    Mesh r;
    r.points = m.points;
    r.cellCount = m.cellCount;
    r.sourceName = m.sourceName;
    for (uint32_t g = 0; g < m.faceCount(); ++g) {
        if (g == f) r.addFace(vertices.data(), uint32_t(vertices.size()), m.owner[g], m.neighbour[g]);
        else r.addFace(m.faceBegin(g), m.faceSize(g), m.owner[g], m.neighbour[g]);
    }
    return r;
}

std::vector<uint32_t> verticesOf(const Mesh& m, uint32_t f) { return {m.faceBegin(f), m.faceBegin(f) + m.faceSize(f)}; }

void expectError(const Mesh& m, const std::string& fragment) {
    const std::string e = errorOf([&] { validateMesh(m); });
    EXPECT_NE(e.find("box.test: "), std::string::npos) << e;
    EXPECT_NE(e.find(fragment), std::string::npos) << e;
}

TEST(Validate, GeneratedMeshesAreValid) {
    for (const char* spec : {"gen:hexbox", "gen:mixed?nx=6&ny=5&nz=4", "gen:poly?cells=2000", "gen:poly?cells=500&fine=27&seed=9"}) {
        const std::vector<std::string> problems = findMeshProblems(generateMesh(spec));
        EXPECT_TRUE(problems.empty()) << spec << ": " << problems.front();
    }
}

TEST(Validate, EmptyMesh) {
    Mesh m;
    m.sourceName = "box.test";
    expectError(m, "the mesh is empty (0 cells, 0 faces, 0 points)");
}

TEST(Validate, ArraysOfDifferentLengths) {
    Mesh m = box();
    m.neighbour.pop_back();
    expectError(m, "36 owner entries but 35 neighbour entries");
}

TEST(Validate, FaceWithTwoVertices) {
    const Mesh m = box();
    std::vector<uint32_t> v = verticesOf(m, 4);
    v.resize(2);
    expectError(withFace(m, 4, v), "face 4 has 2 vertices (a face needs at least 3)");
}

TEST(Validate, VertexOutOfRange) {
    Mesh m = box();
    m.faceVertices[m.faceOffsets[7] + 1] = 999;
    expectError(m, "face 7 uses vertex 999 but there are only 27 points");
}

TEST(Validate, RepeatedVertex) {
    const Mesh m = box();
    std::vector<uint32_t> v = verticesOf(m, 3);
    v[2] = v[0];
    expectError(withFace(m, 3, v), "face 3 uses vertex " + std::to_string(v[0]) + " more than once");
}

TEST(Validate, NonFiniteCoordinate) {
    Mesh m = box();
    m.points[5].y = NAN;
    expectError(m, "point 5 has a non-finite coordinate");
    m.points[5].y = INFINITY;
    expectError(m, "point 5 has a non-finite coordinate");
}

TEST(Validate, OwnerAndNeighbourOutOfRangeOrEqual) {
    Mesh m = box();
    m.owner[2] = 8;
    expectError(m, "face 2 has owner cell 8 outside 0..7");
    m = box();
    m.neighbour[2] = -5;
    expectError(m, "face 2 has neighbour cell -5 outside 0..7");
    m = box();
    m.neighbour[2] = m.owner[2];
    expectError(m, "face 2 has cell " + std::to_string(m.owner[2]) + " as both owner and neighbour");
}

TEST(Validate, OpenCell) {
    Mesh m = box();
    // Drop the last boundary face: its cell has a hole.
    const int32_t cell = m.owner.back();
    m.owner.pop_back();
    m.neighbour.pop_back();
    m.faceOffsets.pop_back();
    m.faceVertices.resize(m.faceOffsets.back());
    expectError(m, "cell " + std::to_string(cell) + " is not closed");
}

TEST(Validate, FaceTheWrongWayRound) {
    const Mesh m = box();
    std::vector<uint32_t> v = verticesOf(m, 0);
    std::reverse(v.begin(), v.end());
    const std::string e = errorOf([&] { validateMesh(withFace(m, 0, v)); });
    EXPECT_NE(e.find("cell " + std::to_string(m.owner[0]) + " is not closed"), std::string::npos) << e;
    EXPECT_NE(e.find("used 0 time(s) in one direction and 2 in the other"), std::string::npos) << e;
    EXPECT_NE(e.find("1 further problems"), std::string::npos) << e;  // the neighbour is open too
}

TEST(Validate, CellWithItsFacesInward) {
    Mesh m = generateMesh("gen:hexbox?nx=1&ny=1&nz=1");
    m.sourceName = "box.test";
    for (uint32_t f = 0; f < m.faceCount(); ++f)
        std::reverse(m.faceVertices.begin() + m.faceOffsets[f], m.faceVertices.begin() + m.faceOffsets[f + 1]);
    expectError(m, "cell 0 has volume -1.0");
}

TEST(Validate, CellWithoutFaces) {
    Mesh m = box();
    m.cellCount = 9;
    expectError(m, "cell 8 has no faces");
}

TEST(Validate, ProblemsOfALargeMeshComeInCellOrder) {
    // Large enough to be checked in several ranges at once: the order must not depend on that.
    Mesh m = generateMesh("gen:hexbox?nx=40&ny=40&nz=40");
    for (uint32_t f : {m.faceCount() / 2 - 1000, 10u})  // internal faces
        std::reverse(m.faceVertices.begin() + m.faceOffsets[f], m.faceVertices.begin() + m.faceOffsets[f + 1]);
    const std::vector<std::string> problems = findMeshProblems(m, 10);
    ASSERT_EQ(problems.size(), 4u);
    std::vector<uint32_t> cells;
    for (const std::string& p : problems) cells.push_back(uint32_t(std::stoul(p.substr(p.find("cell ") + 5))));
    EXPECT_TRUE(std::is_sorted(cells.begin(), cells.end()));
    EXPECT_EQ(cells.front(), uint32_t(std::min(m.owner[10], m.neighbour[10])));
    EXPECT_EQ(findMeshProblems(m, 3).size(), 3u);
}

TEST(Validate, ReportsSeveralProblems) {
    Mesh m = box();
    m.points[0].x = NAN;
    m.points[1].z = NAN;
    m.owner[3] = 77;
    const std::vector<std::string> problems = findMeshProblems(m, 10);
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_NE(problems[0].find("point 0"), std::string::npos);
    EXPECT_NE(problems[2].find("face 3 has owner cell 77"), std::string::npos);
    EXPECT_EQ(findMeshProblems(m, 2).size(), 2u);
}

}  // namespace
}  // namespace facetray::mesh
