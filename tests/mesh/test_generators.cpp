#include <gtest/gtest.h>

#include "mesh/cell_types.h"
#include "mesh/generators/generate.h"
#include "mesh/geometry.h"
#include "mesh/validate.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

using testing::errorOf;

// Largest distance of a face's vertices from the plane through its centroid normal to its
// area vector, relative to the square root of its area.
double nonPlanarity(const Mesh& m, uint32_t f) {
    const FaceGeometry g = faceGeometry(m, f);
    const double area = glm::length(g.areaVector);
    const glm::dvec3 normal = g.areaVector / area;
    double worst = 0.0;
    for (uint32_t i = 0; i < m.faceSize(f); ++i) worst = std::max(worst, std::abs(glm::dot(m.points[m.faceBegin(f)[i]] - g.centroid, normal)));
    return worst / std::sqrt(area);
}

TEST(Generators, HexBoxCountsAndPatches) {
    const Mesh m = generateMesh("gen:hexbox?nx=4&ny=3&nz=2&sx=4&sy=3&sz=2&seed=7");
    EXPECT_EQ(m.cellCount, 24u);
    EXPECT_EQ(m.points.size(), 5u * 4 * 3);
    EXPECT_EQ(m.faceCount(), 5u * 3 * 2 + 4 * 4 * 2 + 4 * 3 * 3);
    ASSERT_EQ(m.patches.size(), 6u);
    EXPECT_EQ(m.patches[0].name, "xmin");
    EXPECT_EQ(m.patches[0].size, 6u);
    EXPECT_EQ(m.patches[5].start + m.patches[5].size, m.faceCount());
    const Bounds b = meshBounds(m);
    EXPECT_EQ(b.hi, glm::dvec3(4, 3, 2));
    EXPECT_EQ(m.sourceName, "gen:hexbox?nx=4&ny=3&nz=2&sx=4&sy=3&sz=2&seed=7");
    EXPECT_EQ(m.fields.timeSteps.size(), 4u);
}

TEST(Generators, DeterministicBySeed) {
    for (const char* name : {"hexbox", "mixed", "poly"}) {
        const std::string spec = std::string("gen:") + name + "?seed=5&" + (std::string(name) == "poly" ? "cells=400" : "nx=5&ny=5&nz=5");
        const Mesh a = generateMesh(spec), b = generateMesh(spec);
        testing::expectSameMesh(a, b);
        const Mesh c = generateMesh(spec.substr(0, spec.find("seed=5")) + "seed=6" + spec.substr(spec.find("seed=5") + 6));
        EXPECT_NE(a.points, c.points) << name;
    }
}

TEST(Generators, PolyIsGeneralPolyhedral) {
    const Mesh m = generateMesh("gen:poly?cells=3000&seed=2");
    EXPECT_TRUE(findMeshProblems(m).empty());
    EXPECT_NEAR(double(m.cellCount), 3000.0, 300.0);
    const auto types = countCellTypes(m);
    EXPECT_GT(types[size_t(CellType::Polyhedron)], 0.8 * m.cellCount);
    EXPECT_GE(maxFacesPerCell(m), 14u);
    EXPECT_GE(maxVerticesPerFace(m), 8u);
    EXPECT_LE(maxVerticesPerFace(m), 32u);
    size_t bigFaces = 0, warped = 0;
    for (uint32_t f = 0; f < m.faceCount(); ++f) {
        bigFaces += m.faceSize(f) > 4;
        warped += nonPlanarity(m, f) > 0.02;
    }
    EXPECT_GT(bigFaces, m.faceCount() / 10);
    EXPECT_GT(warped, m.faceCount() / 10);
    const CellFaces cellFaces = CellFaces::build(m);
    double meanFaces = double(cellFaces.faces.size()) / m.cellCount;
    EXPECT_GT(meanFaces, 8.0);
    std::cout << m.cellCount << " cells, " << m.faceCount() << " faces, mean faces per cell " << meanFaces
              << ", faces with more than 4 vertices " << bigFaces << ", max vertices per face " << maxVerticesPerFace(m) << "\n";
}

TEST(Generators, PolyRespectsMaxFaceVertices) {
    const Mesh m = generateMesh("gen:poly?cells=300&fine=27&max_face_vertices=8");
    EXPECT_LE(maxVerticesPerFace(m), 8u);
    const std::vector<std::string> problems = findMeshProblems(m);
    EXPECT_TRUE(problems.empty()) << problems.front();
}

TEST(Generators, PolyHasNonConvexCells) {
    // A cell is non-convex if some vertex of it lies outside the plane of one of its faces.
    const Mesh m = generateMesh("gen:poly?cells=500&perturbation=0");
    const CellFaces cellFaces = CellFaces::build(m);
    size_t nonConvex = 0;
    for (uint32_t c = 0; c < m.cellCount; ++c) {
        bool found = false;
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1] && !found; ++k) {
            const uint32_t f = cellFaces.faces[k];
            const FaceGeometry g = faceGeometry(m, f);
            const glm::dvec3 out = (m.owner[f] == int32_t(c) ? 1.0 : -1.0) * g.areaVector;
            for (uint32_t k2 = cellFaces.offsets[c]; k2 < cellFaces.offsets[c + 1] && !found; ++k2)
                for (uint32_t i = 0; i < m.faceSize(cellFaces.faces[k2]); ++i)
                    if (glm::dot(m.points[m.faceBegin(cellFaces.faces[k2])[i]] - g.centroid, out) > 1e-9 * glm::length(out)) found = true;
        }
        nonConvex += found;
    }
    EXPECT_GT(nonConvex, m.cellCount / 4);
}

TEST(Generators, BadSpecs) {
    EXPECT_NE(errorOf([] { generateMesh("gen:torus"); }).find("gen:torus: there is no generator 'torus'"), std::string::npos);
    EXPECT_NE(errorOf([] { generateMesh("gen:hexbox?nx=0"); }).find("gives nx=0 outside 1..2048"), std::string::npos);
    EXPECT_NE(errorOf([] { generateMesh("gen:hexbox?nx=two"); }).find("nx=two, which is not an integer"), std::string::npos);
    EXPECT_NE(errorOf([] { generateMesh("gen:poly?size=3"); }).find("unknown parameter 'size' for gen:poly"), std::string::npos);
    EXPECT_NE(errorOf([] { generateMesh("gen:hexbox?nx"); }).find("not key=value"), std::string::npos);
    EXPECT_NE(errorOf([] { generateMesh("gen:hexbox?perturbation=0.9"); }).find("outside"), std::string::npos);
    EXPECT_TRUE(isGeneratorSpec("gen:poly"));
    EXPECT_FALSE(isGeneratorSpec("case/gen:poly"));
}

}  // namespace
}  // namespace facetray::mesh
