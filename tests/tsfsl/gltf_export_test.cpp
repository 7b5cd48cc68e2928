// glTF boundary export, read back with tinygltf.
#include <filesystem>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "io/gltf_export.h"
#include "tsfsl/test_meshes.h"

namespace facetray::tsfsl_test {
namespace {
using namespace mesh;

tinygltf::Model readBack(const std::filesystem::path& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error, warning;
    EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, path.string())) << error;
    return model;
}

const float* floats(const tinygltf::Model& model, int accessor) {
    const tinygltf::Accessor& a = model.accessors[accessor];
    const tinygltf::BufferView& v = model.bufferViews[a.bufferView];
    return reinterpret_cast<const float*>(model.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset);
}

std::filesystem::path output(const char* name) {
    std::filesystem::create_directories(FACETRAY_TEST_OUTPUT_DIR);
    return std::filesystem::path(FACETRAY_TEST_OUTPUT_DIR) / name;
}

TEST(GltfExport, HexBlockWithPointValuesHasTwoTrianglesPerBoundaryQuad) {
    const Mesh m = hexBlock(3, 2, 2, 0.1);
    std::vector<float> values(m.points.size());
    for (size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(m.points[i].x);
    const auto path = output("hex_block_boundary.glb");
    const io::BoundaryExportSummary summary = io::exportBoundaryGlb(m, &values, path);
    const uint64_t boundaryQuads = 2 * (3 * 2 + 3 * 2 + 2 * 2);
    EXPECT_EQ(summary.triangles, 2 * boundaryQuads);
    EXPECT_FLOAT_EQ(summary.valueMin, 0.0f);
    EXPECT_FLOAT_EQ(summary.valueMax, 3.0f);

    const tinygltf::Model model = readBack(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    const tinygltf::Primitive& p = model.meshes[0].primitives.at(0);
    EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
    EXPECT_EQ(model.accessors[p.indices].count, 3 * 2 * boundaryQuads);
    const int position = p.attributes.at("POSITION"), colour = p.attributes.at("COLOR_0");
    ASSERT_EQ(model.accessors[position].count, 4 * boundaryQuads);
    ASSERT_EQ(model.accessors[colour].count, 4 * boundaryQuads);
    EXPECT_EQ(model.accessors[colour].type, TINYGLTF_TYPE_VEC3);
    // x = 0 is the cool end of the map, x = 3 the warm end.
    const float* xyz = floats(model, position);
    const float* rgb = floats(model, colour);
    for (size_t i = 0; i < model.accessors[position].count; ++i) {
        if (xyz[3 * i] == 0.0f) {
            EXPECT_GT(rgb[3 * i + 2], rgb[3 * i]) << "vertex " << i;
        }
        if (xyz[3 * i] == 3.0f) {
            EXPECT_GT(rgb[3 * i], rgb[3 * i + 2]) << "vertex " << i;
        }
    }
}

TEST(GltfExport, FannedFacesAndCellValues) {
    const Mesh m = prismStack(7, 3);
    const std::vector<float> values = {1.0f, 2.0f, 3.0f};
    const auto path = output("prism_stack_boundary.glb");
    const io::BoundaryExportSummary summary = io::exportBoundaryGlb(m, &values, path);
    // Two 7-gons fanned (7 triangles, 8 vertices each) and 21 side quads.
    EXPECT_EQ(summary.triangles, 2u * 7 + 21u * 2);
    EXPECT_EQ(summary.vertices, 2u * 8 + 21u * 4);
    const tinygltf::Model model = readBack(path);
    const tinygltf::Primitive& p = model.meshes.at(0).primitives.at(0);
    EXPECT_EQ(model.accessors[p.attributes.at("POSITION")].count, summary.vertices);
    EXPECT_EQ(model.accessors[p.indices].count, 3 * summary.triangles);
}

TEST(GltfExport, WithoutValuesAndWithWrongLengths) {
    const Mesh m = hexBlock(2, 2, 2);
    EXPECT_EQ(io::exportBoundaryGlb(m, nullptr, output("plain.glb")).triangles, 48u);
    const std::vector<float> wrong(5, 1.0f);
    try {
        io::exportBoundaryGlb(m, &wrong, output("wrong.glb"));
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("5 values fit neither the 27 points nor the 8 cells"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(output("wrong.glb")));
}

}  // namespace
}  // namespace facetray::tsfsl_test
