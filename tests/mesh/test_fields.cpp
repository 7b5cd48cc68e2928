#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "mesh/cell_builder.h"
#include "mesh/generators/generate.h"
#include "mesh/geometry.h"
#include "mesh/point_interpolation.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

using testing::errorOf;

// Two unit-section hexes side by side along x, of lengths 0.25 and 0.75.
Mesh unequalPair() {
    Mesh m = generateMesh("gen:hexbox?nx=2&ny=1&nz=1&perturbation=0");
    for (glm::dvec3& p : m.points)
        if (std::abs(p.x - 0.5) < 1e-12) p.x = 0.25;
    return m;
}

FieldData cellField(const Mesh& m, std::vector<float> values) {
    return FieldData{{"f", FieldLocation::Cell, int(values.size() / m.cellCount)}, "0", std::move(values)};
}

TEST(CellToPoint, WeightingsOnAnUnequalPair) {
    const Mesh m = unequalPair();
    const FieldData f = cellField(m, {10.0f, 20.0f});
    uint32_t middle = 0, corner = 0;
    for (uint32_t p = 0; p < m.points.size(); ++p) {
        if (m.points[p] == glm::dvec3(0.25, 0, 0)) middle = p;
        if (m.points[p] == glm::dvec3(1, 1, 1)) corner = p;
    }
    const FieldData average = cellToPoint(m, f, PointWeighting::Average);
    const FieldData volume = cellToPoint(m, f, PointWeighting::CellVolume);
    const FieldData distance = cellToPoint(m, f, PointWeighting::InverseDistance);
    EXPECT_EQ(average.info.location, FieldLocation::Point);
    EXPECT_FLOAT_EQ(average.values[middle], 15.0f);
    EXPECT_FLOAT_EQ(volume.values[middle], 0.25f * 10.0f + 0.75f * 20.0f);
    const double d0 = std::sqrt(0.125 * 0.125 + 0.5), d1 = std::sqrt(0.375 * 0.375 + 0.5);
    EXPECT_NEAR(distance.values[middle], (10.0 / d0 + 20.0 / d1) / (1.0 / d0 + 1.0 / d1), 1e-4);
    for (const FieldData* d : {&average, &volume, &distance}) EXPECT_FLOAT_EQ(d->values[corner], 20.0f);
}

TEST(CellToPoint, AverageReproducesLinearFieldsInsideAUniformGrid) {
    const Mesh m = generateMesh("gen:hexbox?nx=4&ny=4&nz=4&perturbation=0");
    const std::vector<glm::dvec3> centres = cellCentres(m);
    std::vector<float> values;
    for (const glm::dvec3& c : centres) values.push_back(float(1.0 + 2.0 * c.x - 3.0 * c.y + 0.5 * c.z));
    const CellToPointInterpolator interpolator(m, PointWeighting::InverseDistance);
    const FieldData points = interpolator.apply(cellField(m, values));
    size_t interior = 0;
    for (uint32_t p = 0; p < m.points.size(); ++p) {
        const glm::dvec3 x = m.points[p];
        if (glm::any(glm::lessThan(x, glm::dvec3(0.01))) || glm::any(glm::greaterThan(x, glm::dvec3(0.99)))) continue;
        EXPECT_NEAR(points.values[p], 1.0 + 2.0 * x.x - 3.0 * x.y + 0.5 * x.z, 1e-5);
        ++interior;
    }
    EXPECT_EQ(interior, 27u);
}

TEST(CellToPoint, VectorsKeepTheirComponentsAndConstantsStayConstant) {
    const Mesh m = generateMesh("gen:poly?cells=100&seed=3");
    std::vector<float> v;
    for (uint32_t c = 0; c < m.cellCount; ++c) v.insert(v.end(), {1.0f, -2.0f, 3.0f});
    for (PointWeighting w : {PointWeighting::Average, PointWeighting::CellVolume, PointWeighting::InverseDistance}) {
        const FieldData p = cellToPoint(m, cellField(m, v), w);
        ASSERT_EQ(p.values.size(), 3 * m.points.size());
        for (size_t i = 0; i < p.values.size(); i += 3) {
            ASSERT_NEAR(p.values[i], 1.0f, 1e-5);
            ASSERT_NEAR(p.values[i + 1], -2.0f, 1e-5);
            ASSERT_NEAR(p.values[i + 2], 3.0f, 1e-5);
        }
    }
}

TEST(CellToPoint, RejectsAFieldOfAnotherMesh) {
    const Mesh m = unequalPair();
    EXPECT_NE(errorOf([&] { cellToPoint(m, cellField(m, {1, 2, 3}), PointWeighting::Average); }).find("not a cell field of this mesh"),
              std::string::npos);
}

TEST(PointToCellMean, EveryPointOfTheCellCountsOnce) {
    // A pyramid's apex lies on four faces and each base corner on three: a mean over face
    // vertices would weight them unequally.
    CellBuilder builder("pyramid");
    const uint32_t ids[] = {0, 1, 2, 3, 4};
    builder.addCell(VtkCellType::Pyramid, ids);
    const Mesh m = builder.finish({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}});
    const std::vector<float> values = {1.0f, 2.0f, 3.0f, 4.0f, 10.0f};
    EXPECT_FLOAT_EQ(pointToCellMean(m, values).at(0), 4.0f);
    EXPECT_NE(errorOf([&] { pointToCellMean(m, std::vector<float>(4, 0.0f)); }).find("4 point values for 5 points"),
              std::string::npos);
}

TEST(PointToCellMean, ALinearFieldGivesItsValueAtTheVertexMeanOfEveryCell) {
    const Mesh m = generateMesh("gen:mixed?nx=4&ny=4&nz=4");
    const CellFaces cellFaces = CellFaces::build(m);
    std::vector<float> values;
    for (const glm::dvec3& p : m.points) values.push_back(float(1.0 + 2.0 * p.x - 3.0 * p.y + 0.5 * p.z));
    const std::vector<float> means = pointToCellMean(m, values);
    for (uint32_t c = 0; c < m.cellCount; ++c) {
        std::vector<uint32_t> points;
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1]; ++k)
            for (uint32_t i = 0; i < m.faceSize(cellFaces.faces[k]); ++i) points.push_back(m.faceBegin(cellFaces.faces[k])[i]);
        std::sort(points.begin(), points.end());
        points.erase(std::unique(points.begin(), points.end()), points.end());
        glm::dvec3 mean(0.0);
        for (uint32_t p : points) mean += m.points[p] / double(points.size());
        EXPECT_NEAR(means[c], 1.0 + 2.0 * mean.x - 3.0 * mean.y + 0.5 * mean.z, 1e-5) << "cell " << c;
    }
}

TEST(FieldCatalog, DerivedScalarsOfVectors) {
    const Mesh m = generateMesh("gen:hexbox?nx=3&ny=2&nz=2");
    const std::vector<FieldInfo> scalars = m.fields.scalarFields();
    std::vector<std::string> names;
    for (const FieldInfo& f : scalars) names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{"temperature", "pressure", "velocity_mag", "velocity_x", "velocity_y", "velocity_z"}));
    ASSERT_TRUE(m.fields.resolve("velocity_z"));
    EXPECT_EQ(m.fields.resolve("velocity_z")->components, 1);
    EXPECT_FALSE(m.fields.resolve("pressure_x"));  // scalars have no components
    EXPECT_FALSE(m.fields.resolve("velocity_w"));
    const FieldData v = m.fields.load(m, "velocity", "2");
    const FieldData z = m.fields.load(m, "velocity_z", "2");
    const FieldData mag = m.fields.load(m, "velocity_mag", "2");
    for (uint32_t c = 0; c < m.cellCount; ++c) {
        EXPECT_EQ(z.values[c], v.values[3 * c + 2]);
        EXPECT_NEAR(mag.values[c], std::hypot(v.values[3 * c], v.values[3 * c + 1], v.values[3 * c + 2]), 1e-6);
    }
    EXPECT_EQ(z.info.location, FieldLocation::Cell);
}

TEST(FieldCatalog, TimesMatchByValue) {
    FieldCatalog catalog;
    catalog.timeSteps = {"0", "0.5", "10"};
    ASSERT_NE(catalog.findTime("0.50"), nullptr);
    EXPECT_EQ(*catalog.findTime("0.50"), "0.5");
    EXPECT_EQ(*catalog.findTime("1e1"), "10");
    EXPECT_EQ(catalog.findTime("2"), nullptr);
    EXPECT_EQ(catalog.findTime("abc"), nullptr);
}

TEST(FieldCatalog, LoadsOnlyWhatIsAskedAndChecksIt) {
    Mesh m = generateMesh("gen:hexbox?nx=2&ny=2&nz=2");
    int calls = 0;
    m.fields.fields = {{"good", FieldLocation::Cell, 1}, {"short", FieldLocation::Point, 1}, {"nan", FieldLocation::Cell, 1}};
    m.fields.loader = [&calls](const Mesh& mesh, const FieldInfo& f, const std::string& time) {
        ++calls;
        FieldData d{f, time, std::vector<float>(f.name == "short" ? 3 : mesh.cellCount, 1.0f)};
        if (f.name == "nan") d.values[5] = NAN;
        return d;
    };
    EXPECT_EQ(calls, 0);
    EXPECT_EQ(m.fields.load(m, "good", "1").values.size(), 8u);
    EXPECT_EQ(calls, 1);
    EXPECT_NE(errorOf([&] { m.fields.load(m, "short", "1"); }).find("has 3 values but the mesh needs 27 (1 per point)"), std::string::npos);
    EXPECT_NE(errorOf([&] { m.fields.load(m, "nan", "3"); }).find("field 'nan' at time 3 has the non-finite value nan at cell 5"),
              std::string::npos);
}

TEST(AnalyticFields, SmoothAndMovingInTime) {
    const Mesh m = generateMesh("gen:mixed?nx=4&ny=4&nz=4");
    const FieldData t0 = m.fields.load(m, "temperature", "0");
    const FieldData t3 = m.fields.load(m, "temperature", "3");
    ASSERT_EQ(t0.values.size(), m.points.size());
    EXPECT_NE(t0.values, t3.values);
    const auto [lo, hi] = std::minmax_element(t0.values.begin(), t0.values.end());
    EXPECT_GE(*lo, 300.0f);
    EXPECT_LE(*hi, 312.0f);
    EXPECT_GT(*hi - *lo, 3.0f);
    const FieldData p = m.fields.load(m, "pressure", "1");
    EXPECT_EQ(p.values.size(), m.cellCount);
}

}  // namespace
}  // namespace facetray::mesh
