// The vertex texels the device traversal reads (engine/volume/device_vertices.h): positions
// with the scalar in w, fan centroids given the mean of their ring's values.
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "mesh/tsfsl/packed.h"
#include "mesh/tsfsl/traversal.h"
#include "tsfsl/test_meshes.h"
#include "volume/device_vertices.h"

namespace facetray::unstructured_test {
namespace {

// Hexagonal prisms: their hexagons are fans, each with a centroid vertex.
struct FanMesh {
    mesh::Mesh mesh = tsfsl_test::prismStack(6, 2);
    mesh::tsfsl::PackedTsfsl tsfsl = mesh::tsfsl::buildTsfsl(mesh);
    std::vector<volume::VertexValue> pointValues;
    FanMesh() {
        for (const glm::dvec3& p : mesh.points) pointValues.push_back({float(p.x + 2.0 * p.y), float(p.z + 1.0)});
    }
};

TEST(DeviceVertices, FanCentroidsTakeTheMeanOfTheirRing) {
    const FanMesh m;
    ASSERT_GT(m.tsfsl.centroidCount, 0u) << "the mesh must have fans, or the test proves nothing";
    const std::vector<volume::VertexValue> values = volume::vertexValues(m.tsfsl, m.pointValues);
    ASSERT_EQ(values.size(), m.tsfsl.vertexCount());
    for (uint32_t v = 0; v < m.tsfsl.pointCount; ++v) EXPECT_EQ(values[v], m.pointValues[v]) << "point " << v;
    uint32_t fans = 0;
    for (uint32_t f = 0; f < m.mesh.faceCount(); ++f) {
        if (m.mesh.faceSize(f) <= 4) continue;
        const mesh::tsfsl::FaceGeometry face = mesh::tsfsl::faceGeometry(m.tsfsl.words, m.tsfsl.faceAddress[f]);
        ASSERT_TRUE(face.fan);
        volume::VertexValue mean(0.0f);
        for (const uint32_t* p = m.mesh.faceBegin(f); p != m.mesh.faceBegin(f) + m.mesh.faceSize(f); ++p)
            mean += m.pointValues[*p] / float(m.mesh.faceSize(f));
        EXPECT_NEAR(values[face.centroid].x, mean.x, 1e-5f) << "face " << f;
        EXPECT_NEAR(values[face.centroid].y, mean.y, 1e-5f) << "face " << f;
        ++fans;
    }
    EXPECT_EQ(fans, m.tsfsl.centroidCount);
}

TEST(DeviceVertices, TexelsHoldThePositionAndTheScalar) {
    const FanMesh m;
    const std::vector<volume::VertexValue> values = volume::vertexValues(m.tsfsl, m.pointValues);
    const std::vector<glm::vec4> texels = volume::deviceVertices(m.tsfsl.vertices, values);
    const std::vector<glm::vec4> bare = volume::deviceVertices(m.tsfsl.vertices, {});
    ASSERT_EQ(texels.size(), m.tsfsl.vertexCount());
    ASSERT_EQ(bare.size(), m.tsfsl.vertexCount());
    for (uint32_t v = 0; v < m.tsfsl.vertexCount(); ++v) {
        const glm::vec3 p(m.tsfsl.vertices[3 * v], m.tsfsl.vertices[3 * v + 1], m.tsfsl.vertices[3 * v + 2]);
        EXPECT_EQ(glm::vec4(p, values[v].x), texels[v]) << "vertex " << v;
        EXPECT_EQ(glm::vec4(p, 0.0f), bare[v]) << "vertex " << v;
    }
}

TEST(DeviceVertices, ValuesThatDoNotFitAreRefused) {
    const FanMesh m;
    std::vector<volume::VertexValue> tooFew(m.pointValues.begin(), m.pointValues.end() - 1);
    EXPECT_THROW(volume::vertexValues(m.tsfsl, tooFew), std::invalid_argument);
    EXPECT_THROW(volume::deviceVertices(m.tsfsl.vertices, m.pointValues), std::invalid_argument)
        << "one value per point is one too few per vertex where there are centroids";
}

}  // namespace
}  // namespace facetray::unstructured_test
