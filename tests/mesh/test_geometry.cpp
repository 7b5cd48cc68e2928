#include <fstream>
#include <numeric>
#include <sstream>

#include <gtest/gtest.h>

#include "mesh/generators/generate.h"
#include "mesh/geometry.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

TEST(Geometry, UnitCubeFaceAndCell) {
    const Mesh cube = generateMesh("gen:hexbox?nx=1&ny=1&nz=1&sx=2&sy=3&sz=4");
    ASSERT_EQ(cube.faceCount(), 6u);
    double outward = 0.0;
    for (uint32_t f = 0; f < 6; ++f) {
        const FaceGeometry g = faceGeometry(cube, f);
        // Each face's area vector points away from the box centre.
        outward += glm::dot(g.areaVector, g.centroid - glm::dvec3(1.0, 1.5, 2.0)) > 0.0;
    }
    EXPECT_EQ(outward, 6.0);
    const FaceGeometry xmin = faceGeometry(cube, cube.patches[0].start);
    EXPECT_NEAR(glm::length(xmin.areaVector - glm::dvec3(-12.0, 0.0, 0.0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(xmin.centroid - glm::dvec3(0.0, 1.5, 2.0)), 0.0, 1e-12);
    const CellGeometry cells = computeCellGeometry(cube);
    EXPECT_NEAR(cells.volumes[0], 24.0, 1e-12);
    EXPECT_NEAR(glm::length(cells.centroids[0] - glm::dvec3(1.0, 1.5, 2.0)), 0.0, 1e-12);
}

TEST(Geometry, NonPlanarQuadCentroidAndArea) {
    // A saddle quad: the fan around its vertex average is four triangles, not two.
    Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0.5}, {1, 1, 0}, {0, 1, 0.5}};
    const uint32_t quad[4] = {0, 1, 2, 3};
    m.addFace(quad, 4, 0, kNoCell);
    m.cellCount = 1;
    const FaceGeometry g = faceGeometry(m, 0);
    EXPECT_NEAR(g.centroid.x, 0.5, 1e-12);
    EXPECT_NEAR(g.centroid.y, 0.5, 1e-12);
    EXPECT_NEAR(g.centroid.z, 0.25, 1e-12);
    EXPECT_NEAR(g.areaVector.z, 1.0, 1e-12);  // the projection onto z is the unit square
    EXPECT_NEAR(g.areaVector.x, 0.0, 1e-12);
}

TEST(Geometry, VolumesOfPerturbedMeshesAddUpToTheBox) {
    for (const char* spec : {"gen:hexbox?nx=5&ny=4&nz=3&perturbation=0.35&sx=2", "gen:mixed?nx=6&ny=5&nz=4", "gen:poly?cells=200"}) {
        const Mesh m = generateMesh(spec);
        const std::vector<double> v = cellVolumes(m);
        const double total = std::accumulate(v.begin(), v.end(), 0.0);
        const Bounds b = meshBounds(m);
        EXPECT_NEAR(total, b.extent().x * b.extent().y * b.extent().z, 1e-9) << spec;
        EXPECT_GT(*std::min_element(v.begin(), v.end()), 0.0) << spec;
    }
}

// Volumes and centres of the real polyhedra agree with OpenFOAM's writeCellVolumes and
// writeCellCentres (written with 6 significant digits; OpenFOAM puts each face's pyramid on
// its centroid rather than on the fan, hence a small tolerance for warped faces).
TEST(Geometry, HotRoomDualMatchesOpenFoam) {
    const Mesh mesh = readOpenFoamCase(testing::hotRoomDual());
    const CellGeometry g = computeCellGeometry(mesh);
    std::ifstream csv(testing::hotRoomDual() / "hotRoomDual_cells.csv");
    std::string line;
    std::getline(csv, line);
    ASSERT_NE(line.find("volume"), std::string::npos);
    double worstVolume = 0.0, worstCentre = 0.0, total = 0.0;
    size_t rows = 0;
    while (std::getline(csv, line)) {
        std::istringstream row(line);
        char comma;
        uint32_t cell;
        double x, y, z, volume;
        row >> cell >> comma >> x >> comma >> y >> comma >> z >> comma >> volume;
        ASSERT_LT(cell, mesh.cellCount);
        worstVolume = std::max(worstVolume, std::abs(g.volumes[cell] - volume) / volume);
        worstCentre = std::max(worstCentre, glm::length(g.centroids[cell] - glm::dvec3(x, y, z)));
        ++rows;
    }
    for (double v : g.volumes) total += v;
    EXPECT_EQ(rows, 10547u);
    EXPECT_NEAR(total, 500.0, 1e-9);
    EXPECT_LT(worstVolume, 2e-3);
    EXPECT_LT(worstCentre, 5e-3);  // cells are ~0.2 m across; the difference comes from warped faces
    std::cout << "largest relative volume difference " << worstVolume << ", largest centre distance " << worstCentre << "\n";
}

}  // namespace
}  // namespace facetray::mesh
