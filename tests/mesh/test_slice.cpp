// Slice planes: the section of every generator has the area of the box's section, closes in
// every cell, and carries linear point fields exactly; ear clipping of non-convex polygons.
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "mesh/generators/generate.h"
#include "mesh/slice.h"

namespace facetray::mesh {
namespace {

double triangleArea(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return 0.5 * glm::length(glm::cross(glm::dvec3(b - a), glm::dvec3(c - a)));
}

double sliceArea(const SliceGeometry& slice) {
    double area = 0.0;
    for (size_t t = 0; t < slice.triangleCount(); ++t)
        area += triangleArea(slice.positions[3 * t], slice.positions[3 * t + 1], slice.positions[3 * t + 2]);
    return area;
}

double polygonArea(std::span<const glm::dvec2> p) {
    double area = 0.0;
    for (size_t i = 0; i < p.size(); ++i) area += p[i].x * p[(i + 1) % p.size()].y - p[i].y * p[(i + 1) % p.size()].x;
    return 0.5 * area;
}

std::vector<float> cellIndices(const Mesh& mesh) {
    std::vector<float> values(mesh.cellCount);
    std::iota(values.begin(), values.end(), 0.0f);
    return values;
}

TEST(Slice, AxisPlaneCoversTheBoxSectionOnEveryGenerator) {
    for (const char* spec : {"gen:hexbox?nx=6&ny=5&nz=7", "gen:mixed?nx=5&ny=5&nz=5", "gen:poly?cells=600"}) {
        SCOPED_TRACE(spec);
        const Mesh mesh = generateMesh(spec);
        const SliceGeometry slice = sliceMesh(mesh, {{0.5, 0.5, 0.437}, {0.0, 0.0, 1.0}}, cellIndices(mesh), FieldLocation::Cell);
        EXPECT_EQ(slice.openSections, 0u);
        EXPECT_GT(slice.cutCells, 0u);
        EXPECT_NEAR(sliceArea(slice), 1.0, 1e-5);
        for (const glm::vec3& p : slice.positions) EXPECT_NEAR(p.z, 0.437f, 1e-6f);
        // Each polygon takes its cell's value.
        for (size_t t = 0; t < slice.triangleCount(); ++t)
            for (int k = 0; k < 3; ++k) ASSERT_EQ(slice.values[3 * t + k], float(slice.cells[t]));
    }
}

TEST(Slice, ObliquePlaneThroughNonConvexPolyhedraHasTheHexagonsArea) {
    const Mesh mesh = generateMesh("gen:poly?cells=2000");
    const SliceGeometry slice = sliceMesh(mesh, {{0.5, 0.5, 0.5}, {1.0, 1.0, 1.0}}, cellIndices(mesh), FieldLocation::Cell);
    EXPECT_EQ(slice.openSections, 0u);
    // The plane x + y + z = 1.5 cuts the unit cube in a regular hexagon of side sqrt(1/2).
    EXPECT_NEAR(sliceArea(slice), 3.0 * std::sqrt(3.0) / 4.0, 1e-4);
}

TEST(Slice, LinearPointFieldIsExactAtEveryCorner) {
    const Mesh mesh = generateMesh("gen:mixed?nx=5&ny=4&nz=6");
    std::vector<float> field(mesh.points.size());
    for (size_t i = 0; i < field.size(); ++i) field[i] = float(mesh.points[i].x + 2.0 * mesh.points[i].y - 3.0 * mesh.points[i].z);
    const SliceGeometry slice = sliceMesh(mesh, {{0.3, 0.6, 0.5}, {0.2, -1.0, 0.4}}, field, FieldLocation::Point);
    ASSERT_GT(slice.triangleCount(), 0u);
    for (size_t i = 0; i < slice.positions.size(); ++i) {
        const glm::vec3& p = slice.positions[i];
        EXPECT_NEAR(slice.values[i], p.x + 2.0f * p.y - 3.0f * p.z, 2e-5f);
    }
}

TEST(Slice, PlaneOutsideTheMeshCutsNothing) {
    const Mesh mesh = generateMesh("gen:hexbox?nx=3&ny=3&nz=3");
    const SliceGeometry slice = sliceMesh(mesh, {{0.0, 0.0, 2.0}, {0.0, 0.0, 1.0}}, cellIndices(mesh), FieldLocation::Cell);
    EXPECT_EQ(slice.cutCells, 0u);
    EXPECT_EQ(slice.triangleCount(), 0u);
}

TEST(Slice, RejectsAZeroNormalAndMismatchedValues) {
    const Mesh mesh = generateMesh("gen:hexbox?nx=2&ny=2&nz=2");
    EXPECT_THROW(sliceMesh(mesh, {{0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}}, cellIndices(mesh), FieldLocation::Cell),
                 std::invalid_argument);
    EXPECT_THROW(sliceMesh(mesh, {{0.5, 0.5, 0.5}, {0.0, 0.0, 1.0}}, cellIndices(mesh), FieldLocation::Point),
                 std::invalid_argument);
}

TEST(EarClipping, NonConvexPolygonsKeepTheirArea) {
    const std::vector<std::vector<glm::dvec2>> polygons = {
        {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},                          // L, counter-clockwise
        {{0, 0}, {0, 3}, {1, 3}, {1, 1}, {2, 1}, {2, 3}, {3, 3}, {3, 0}},          // U, clockwise
        {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}},                                  // a collinear corner
        {{1, 0}, {1.3, 0.7}, {2, 1}, {1.3, 1.3}, {1, 2}, {0.7, 1.3}, {0, 1}, {0.7, 0.7}},  // star
    };
    for (const auto& polygon : polygons) {
        const std::vector<uint32_t> triangles = triangulatePolygon(polygon);
        ASSERT_EQ(triangles.size(), 3 * (polygon.size() - 2));
        double area = 0.0;
        for (size_t t = 0; t < triangles.size(); t += 3) {
            const glm::dvec2 tri[3] = {polygon[triangles[t]], polygon[triangles[t + 1]], polygon[triangles[t + 2]]};
            const double a = polygonArea(tri);
            EXPECT_GE(a, -1e-12) << "a triangle winds clockwise";
            area += std::abs(a);
        }
        EXPECT_NEAR(area, std::abs(polygonArea(polygon)), 1e-12);
    }
}

}  // namespace
}  // namespace facetray::mesh
