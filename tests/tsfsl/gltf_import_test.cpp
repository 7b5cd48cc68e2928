// glTF context geometry: a boundary written by export-boundary reads back as the same
// surface; node transforms, triangle strips and material colours are applied; bad files
// are refused by name.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/gltf_export.h"
#include "io/gltf_import.h"
#include "tsfsl/test_meshes.h"

namespace facetray::tsfsl_test {
namespace {

std::filesystem::path output(const char* name) {
    std::filesystem::create_directories(FACETRAY_TEST_OUTPUT_DIR);
    return std::filesystem::path(FACETRAY_TEST_OUTPUT_DIR) / name;
}

double area(const io::GltfTriangles& t) {
    double sum = 0.0;
    for (size_t i = 0; i < t.triangleCount(); ++i)
        sum += 0.5 * glm::length(glm::cross(glm::dvec3(t.positions[3 * i + 1] - t.positions[3 * i]),
                                            glm::dvec3(t.positions[3 * i + 2] - t.positions[3 * i])));
    return sum;
}

TEST(GltfImport, ExportedBoundaryReadsBackAsTheSameSurface) {
    const mesh::Mesh m = hexBlock(3, 2, 2, 0.0);
    const auto path = output("import_hex_block.glb");
    const io::BoundaryExportSummary summary = io::exportBoundaryGlb(m, nullptr, path);
    const io::GltfTriangles triangles = io::importGltfTriangles(path);
    EXPECT_EQ(triangles.triangleCount(), summary.triangles);
    const mesh::Bounds bounds = mesh::meshBounds(m);
    const glm::dvec3 e = bounds.extent();
    EXPECT_NEAR(area(triangles), 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x), 1e-5);
    for (const glm::vec3& p : triangles.positions)
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(glm::dvec3(p), bounds.lo - 1e-6)) &&
                    glm::all(glm::lessThanEqual(glm::dvec3(p), bounds.hi + 1e-6)));
}

TEST(GltfImport, NodeTransformsStripsAndMaterialsApply) {
    // A unit square as a triangle strip, moved by (1, 2, 3) and scaled by 2, half-transparent blue.
    const auto path = output("import_strip.gltf");
    std::ofstream(path) << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0, "translation": [1, 2, 3], "scale": [2, 2, 2]}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 5, "material": 0}]}],
      "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 0.5]}}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 4,
                     "min": [0, 0, 0], "max": [1, 1, 0]}],
      "bufferViews": [{"buffer": 0, "byteLength": 48}],
      "buffers": [{"byteLength": 48, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAACAPwAAgD8AAAAA"}]})";
    const io::GltfTriangles triangles = io::importGltfTriangles(path);
    ASSERT_EQ(triangles.triangleCount(), 2u);
    EXPECT_NEAR(area(triangles), 4.0, 1e-6);
    for (const glm::vec3& p : triangles.positions) {
        EXPECT_FLOAT_EQ(p.z, 3.0f);
        EXPECT_TRUE(p.x == 1.0f || p.x == 3.0f);
        EXPECT_TRUE(p.y == 2.0f || p.y == 4.0f);
    }
    EXPECT_EQ(triangles.colors[1], glm::vec4(0.2f, 0.4f, 0.6f, 0.5f));
    // Strips alternate their winding back: both triangles face the same way.
    const glm::vec3 n0 = glm::cross(triangles.positions[1] - triangles.positions[0], triangles.positions[2] - triangles.positions[0]);
    const glm::vec3 n1 = glm::cross(triangles.positions[4] - triangles.positions[3], triangles.positions[5] - triangles.positions[3]);
    EXPECT_GT(glm::dot(n0, n1), 0.0f);
}

TEST(GltfImport, BadFilesAreRefusedByName) {
    auto error = [](const std::filesystem::path& path) {
        try {
            io::importGltfTriangles(path);
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error(output("missing.glb")).find("missing.glb"), std::string::npos);
    const auto broken = output("broken.gltf");
    std::ofstream(broken) << R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 3}]})";
    EXPECT_NE(error(broken).find("broken.gltf"), std::string::npos);
}

}  // namespace
}  // namespace facetray::tsfsl_test
