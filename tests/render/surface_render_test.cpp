// Slice planes composited with the volume: scenes with opaque and semi-transparent slices
// render on the GPU as the C++ reference does (both cameras, cell and point data, real and
// generated meshes); an opaque slice hides what lies behind it, a semi-transparent one shows
// the volume on both of its sides; bad slices are refused by key.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "graph/frame_graph.h"
#include "io/gltf_export.h"
#include "job/renderer.h"
#include "mesh/generators/generate.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "volume/surface_pass.h"

namespace facetray::job {
namespace {

constexpr uint32_t kSize = 40;

std::string sliceScene(const std::string& data, const std::string& slices, const std::string& extra = "",
                       const char* opacity = "[[0, 0.05], [1, 0.6]]") {
    return R"({"data": )" + data + R"(, "transfer_function": {"opacity": )" + opacity +
           R"(, "unit_distance": 0.5}, "render": {"background": [0.1, 0.1, 0.15]}, "slices": )" + slices + extra + "}";
}

class SurfaceRenderTest : public testing::GpuTest {
protected:
    io::RgbaImage render(const std::string& text, const char* name) {
        scene::Scene s = scene::parseScene(text, std::filesystem::path(FACETRAY_SHARED_DATA_DIR) / "scene.json");
        applyOverrides(s, {.width = kSize, .height = kSize});
        auto renderer = makeRenderer(context(), s);
        io::RgbaImage image, reference;
        renderer->renderFrame(image, false);
        renderer->renderReference(reference, 2);
        testing::expectImagesMatch(name, image, reference, 2e-3, 2e-5);
        return image;
    }
    static double difference(const io::RgbaImage& a, const io::RgbaImage& b) {
        double sum = 0.0;
        for (size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
        return sum;
    }
};

TEST_F(SurfaceRenderTest, SlicesRenderAsTheReference) {
    render(sliceScene(R"({"path": "hotRoomDual", "field": "T", "time": 500})",
                      R"([{"origin": [5, 1, 5], "normal": [0, 1, 0.2]}])"),
           "slice_hotroom_opaque");
    render(sliceScene(R"({"path": "gen:poly?cells=3000"})",
                      R"([{"origin": [0.5, 0.5, 0.5], "normal": [1, 0.3, 0.2], "opacity": 0.5},
                          {"origin": [0.5, 0.4, 0.5], "normal": [0, 1, 0], "opacity": 0.7}])",
                      R"(, "camera": {"position": [2.2, 1.6, 2.5], "focal_point": [0.5, 0.5, 0.5], "projection": "orthographic", "parallel_scale": 0.9})"),
           "slice_poly_two_transparent_orthographic");
    render(sliceScene(R"({"path": "gen:mixed?nx=6&ny=6&nz=6", "field": "pressure"})",
                      R"([{"origin": [0.5, 0.5, 0.45], "normal": [0, 0, 1], "opacity": 0.6}])",
                      R"(, "render": {"sampling": "constant", "background": [0, 0, 0]})"),
           "slice_mixed_cell_data_constant");
}

TEST_F(SurfaceRenderTest, OpaqueSliceHidesTheVolumeBehindIt) {
    // The camera looks down -z at a slice just inside the box's front face: only the thin
    // layer of volume in front of it adds to the slice's colours, the rest is hidden.
    const std::string camera =
        R"(, "camera": {"position": [0.5, 0.5, 3], "focal_point": [0.5, 0.5, 0.5], "projection": "orthographic", "parallel_scale": 0.45})";
    const std::string slice = R"([{"origin": [0.5, 0.5, 0.995], "normal": [0, 0, 1]}])";
    const std::string data = R"({"path": "gen:hexbox?nx=6&ny=6&nz=6", "field": "temperature"})";
    const io::RgbaImage front = render(sliceScene(data, slice, camera), "slice_front");
    const io::RgbaImage alone = render(sliceScene(data, slice, camera, "[[0, 0], [1, 0]]"), "slice_front_alone");
    const io::RgbaImage volume = render(sliceScene(data, R"([{"origin": [0.5, 0.5, -1], "normal": [0, 0, 1]}])", camera),
                                        "slice_outside");
    double largest = 0.0;
    for (size_t i = 0; i < front.pixels.size(); ++i) largest = std::max(largest, double(std::abs(front.pixels[i] - alone.pixels[i])));
    EXPECT_LT(largest, 0.02) << "0.005 of volume in front of the slice";
    EXPECT_GT(difference(front, volume), 10.0) << "the volume alone looks different";
}

TEST_F(SurfaceRenderTest, SemiTransparentSliceShowsTheVolumeOnBothSides) {
    const std::string data = R"({"path": "gen:poly?cells=2000"})";
    const std::string none = R"({"data": )" + data +
                             R"(, "transfer_function": {"opacity": [[0, 0.05], [1, 0.6]], "unit_distance": 0.5}, "render": {"background": [0.1, 0.1, 0.15]}})";
    const io::RgbaImage volume = render(none, "volume_alone");
    const io::RgbaImage opaque = render(sliceScene(data, R"([{"origin": [0.5, 0.5, 0.5], "normal": [0.2, 0.1, 1]}])"), "opaque");
    const io::RgbaImage half =
        render(sliceScene(data, R"([{"origin": [0.5, 0.5, 0.5], "normal": [0.2, 0.1, 1], "opacity": 0.5}])"), "half");
    const io::RgbaImage seen = render(sliceScene(data, R"([{"origin": [0.5, 0.5, 0.5], "normal": [0.2, 0.1, 1]}])", "",
                                                 "[[0, 0], [1, 0]]"),
                                      "slice_alone");
    EXPECT_GT(difference(volume, opaque), 1.0);
    EXPECT_GT(difference(half, opaque), 1.0);
    EXPECT_GT(difference(half, volume), 1.0);
    // With a transparent volume the slice alone is left, opaque where it covers a pixel.
    size_t covered = 0;
    for (size_t i = 3; i < seen.pixels.size(); i += 4)
        if (seen.pixels[i] > 0.0f) {
            EXPECT_FLOAT_EQ(seen.pixels[i], 1.0f);
            ++covered;
        }
    EXPECT_GT(covered, kSize * kSize / 8);
}

TEST_F(SurfaceRenderTest, ContextGeometryRendersAsTheReference) {
    // A small box inside the unit-cube mesh, written as glTF by the boundary export.
    const std::filesystem::path glb = std::filesystem::path(::testing::TempDir()) / "context_box.glb";
    io::exportBoundaryGlb(mesh::generateMesh("gen:hexbox?nx=1&ny=1&nz=1&sx=0.45&sy=0.45&sz=0.45&perturbation=0"), nullptr,
                          glb);
    const std::string data = R"({"path": "gen:poly?cells=2000"})";
    auto scene = [&](const std::string& context) {
        return R"({"data": )" + data +
               R"(, "transfer_function": {"opacity": [[0, 0.05], [1, 0.6]], "unit_distance": 0.5},
                   "render": {"background": [0.1, 0.1, 0.15]}, "context": )" + context + "}";
    };
    const io::RgbaImage half = render(scene(R"([{"path": ")" + glb.string() + R"(", "opacity": 0.4, "color": [0.9, 0.8, 0.2]}])"),
                                      "context_half");
    const io::RgbaImage opaque = render(scene(R"([{"path": ")" + glb.string() + R"(", "shaded": false}])"), "context_opaque");
    EXPECT_GT(difference(half, opaque), 1.0);
}

// Triangles covering most of a 384x384 image: a thread per triangle loops over the
// triangle's pixels, more than one invocation may loop over on llvmpipe (65535 iterations of
// all its loops), so its rows are shared among invocations (rowSlices); cut short, each
// triangle would end after its first ~170 rows. A quad in front of the eye, and a slope that
// reaches behind the eye (its pixels are looked for in the whole image) and crosses the quad:
// in front of it in the lower quarter of the image, behind it above, so each of the two
// layers covers nearly every pixel and the pass that peels behind a layer is covered too.
TEST_F(SurfaceRenderTest, TrianglesCoveringTheImageMatchTheReference) {
    constexpr uint32_t kSide = 384, kLayers = 2;
    scene::Camera camera;
    camera.position = {0.0f, 0.0f, 3.0f};
    scene::TransferFunction transfer;
    transfer.colors = {{0.0f, glm::vec3(1.0f)}, {1.0f, glm::vec3(1.0f)}};
    transfer.opacity = {{0.0f, 1.0f}, {1.0f, 1.0f}};
    const std::vector<glm::vec4> table = transfer.sampleTable();
    const volume::MarchFrame frame = volume::makeMarchFrame(camera, transfer, {}, table.size(), kSide, kSide);
    volume::SurfaceMesh surfaces;
    surfaces.materials = {{glm::vec4(0.9f, 0.5f, 0.2f, 0.6f), glm::uvec4(0u, 1u, 0u, 0u)},
                          {glm::vec4(0.2f, 0.6f, 0.9f, 1.0f), glm::uvec4(0u, 1u, 0u, 0u)}};
    const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, uint32_t material) {
        for (const glm::vec3& p : {a, b, c}) surfaces.vertices.emplace_back(p, 0.0f);
        surfaces.materialOf.push_back(material);
    };
    add({-2, -2, 0}, {2, -2, 0.3f}, {2, 2, 0}, 0);
    add({-2, -2, 0}, {2, 2, 0}, {-2, 2, -0.3f}, 0);
    add({-6, -3, 6}, {6, -3, 6}, {0, 3, -8}, 1);

    volume::SurfacePipelines pipelines(context());
    volume::DeviceSurfaces device(context(), surfaces);
    volume::VolumeFrameResources resources(context());
    resources.update(frame, table);
    graph::FrameGraph graph;
    graph::ResourceHandle previous;
    for (uint32_t k = 0; k < kLayers; ++k) {
        const volume::SurfaceLayerImages layer =
            volume::addSurfaceLayer(graph, pipelines, resources, device, frame.camera, kSide, kSide, previous);
        graph.markOutput(layer.color);
        graph.markOutput(layer.depth);
        previous = layer.depth;
    }
    graph::ResourcePool pool(context());
    graph::ExecuteOptions options;
    options.dumpImages = true;
    const graph::ExecuteResult result = graph.execute(context(), pool, options);
    std::vector<io::RgbaImage> colors;
    for (const graph::DumpedImage& d : result.dumps)
        if (d.pass == "surface_shade") {
            colors.push_back({kSide, kSide, std::vector<float>(size_t(kSide) * kSide * 4)});
            std::memcpy(colors.back().pixels.data(), d.texels.data(), colors.back().pixels.size() * sizeof(float));
        }
    ASSERT_EQ(colors.size(), kLayers);

    const std::vector<volume::SurfaceLayer> reference = volume::renderSurfaceLayersReference(surfaces, frame, table, kLayers);
    ASSERT_EQ(reference.size(), kLayers);
    for (uint32_t k = 0; k < kLayers; ++k) {
        io::RgbaImage expected{kSide, kSide, {}};
        size_t covered = 0;
        for (const glm::vec4& c : reference[k].color) {
            expected.pixels.insert(expected.pixels.end(), {c.r, c.g, c.b, c.a});
            covered += c.a > 0.0f ? 1 : 0;
        }
        ASSERT_GT(covered, size_t(2) * 65535) << "layer " << k << " must cover more pixels than one loop may run";
        testing::expectImagesMatch("surfaces_covering_the_image_layer_" + std::to_string(k), colors[k], expected, 2e-3, 2e-5);
    }
}

TEST(SliceScenes, BadSlicesAreRefusedByKey) {
    auto error = [](const std::string& slices) {
        try {
            scene::parseScene(R"({"data": {"path": "gen:hexbox"}, "slices": )" + slices + "}", "s.json");
        } catch (const scene::SceneError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error(R"([{"origin": [0, 0, 0], "normal": [0, 0, 0]}])").find("slices[0].normal"), std::string::npos);
    EXPECT_NE(error(R"([{"origin": [0, 0, 0], "normal": [0, 0, 1], "opacity": 0}])").find("slices[0].opacity"),
              std::string::npos);
    EXPECT_NE(error(R"([{"origin": [0, 0], "normal": [0, 0, 1]}])").find("slices[0].origin"), std::string::npos);
    EXPECT_NE(error(R"([{"origin": [0, 0, 0], "normal": [0, 0, 1], "colour": 1}])").find("colour"), std::string::npos);
    EXPECT_NE(error(R"([])").find("slices"), std::string::npos);
    try {
        scene::parseScene(R"({"data": {"path": "gen:hexbox"}, "context": [{"path": "part.stl"}]})", "s.json");
        ADD_FAILURE() << "an STL file is not glTF";
    } catch (const scene::SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("context[0].path"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace facetray::job
