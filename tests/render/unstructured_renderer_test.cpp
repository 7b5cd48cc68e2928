// The job's polyhedral renderer on the real case: GPU frame against the C++ reference, and
// the automatic switch to constant sampling where cells project to a pixel or less.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "job/renderer.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"

namespace facetray::job {
namespace {

class UnstructuredRendererTest : public testing::GpuTest {
protected:
    io::RgbaImage render(scene::Sampling sampling, uint32_t size) {
        scene::Scene s = scene::loadScene(std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes/hotroom_temperature.json");
        s.render.sampling = sampling;
        applyOverrides(s, {.width = size, .height = size});
        auto renderer = makeRenderer(context(), s);
        io::RgbaImage image;
        renderer->renderFrame(image, false);
        io::RgbaImage reference;
        renderer->renderReference(reference, 2);
        testing::expectImagesMatch("hotroom_" + std::to_string(size), image, reference, 5e-4, 1e-5);
        return image;
    }
};

TEST_F(UnstructuredRendererTest, SubPixelCellsSampleConstant) {
    // At 4x4 a pixel spans more than 2.5 m, wider than any cell: linear switches to constant.
    const io::RgbaImage linear = render(scene::Sampling::Linear, 4);
    const io::RgbaImage constant = render(scene::Sampling::Constant, 4);
    double coverage = 0.0;
    for (size_t i = 3; i < linear.pixels.size(); i += 4) coverage += linear.pixels[i];
    ASSERT_GT(coverage, 0.05) << "the plume must show, or the comparison proves nothing";
    EXPECT_EQ(testing::compareImages(linear, constant, 0.0).maxError, 0.0);
}

TEST_F(UnstructuredRendererTest, CellsOfSeveralPixelsKeepLinearSampling) {
    const io::RgbaImage linear = render(scene::Sampling::Linear, 48);
    const io::RgbaImage constant = render(scene::Sampling::Constant, 48);
    EXPECT_GT(testing::compareImages(linear, constant, 0.0).maxError, 1e-3);
}

// gen:mixed fills a box, so the part of it in any brick's box is convex: each ray crosses it
// once, and the ray setup walks rays that leave a brick's cells in the fringe beyond its box
// (where the cells cut by the box reach) to the box. One depth layer then gives the picture of
// four; starting each layer at the nearest entry instead, the rays that leave the fringe and
// come back lost their part of the brick (up to 0.44 at 128x128 with one layer).
TEST_F(UnstructuredRendererTest, BricksOfAConvexMeshNeedOneDepthLayer) {
    io::RgbaImage images[2];
    for (uint32_t layers : {1u, 4u}) {
        scene::Scene s = scene::loadScene(std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes/gen_mixed.json");
        applyOverrides(s, {.width = 128u, .height = 128u});
        s.render.max_cells_per_brick = 3000;
        s.render.depth_layers = layers;
        auto renderer = makeRenderer(context(), s);
        renderer->renderFrame(images[layers == 1 ? 0 : 1], false);
    }
    testing::expectImagesMatch("convex_bricks_one_layer", images[0], images[1], 1e-6, 1e-7);
}

// One hexahedron seen close up: its faces' triangles cover more pixels than the lanes of one
// subgroup of the ray setup, sharing them, may loop over on llvmpipe (65535 iterations of
// all its loops), so the rows are shared among invocations too (sharedRowSlices); cut
// short, the top of the cube would stand alone and the rest stay empty.
TEST_F(UnstructuredRendererTest, FacesCoveringMostOfTheImageMatchTheReference) {
    scene::Scene s = scene::loadScene(std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes/gen_hexbox.json");
    applyOverrides(s, {.data = "gen:hexbox?nx=1&ny=1&nz=1", .width = 1024u, .height = 1024u});
    auto renderer = makeRenderer(context(), s);  // frames the cube
    s.camera.position = s.camera.focal_point + 0.6f * (s.camera.position - s.camera.focal_point);
    renderer->setCamera(s.camera);
    io::RgbaImage image, reference;
    renderer->renderFrame(image, false);
    renderer->renderReference(reference, 2);
    size_t covered = 0;
    for (size_t i = 3; i < reference.pixels.size(); i += 4) covered += reference.pixels[i] > 0.0f ? 1 : 0;
    ASSERT_GT(covered, size_t(context().subgroupSize()) * 65535)
        << "the cube must cover more pixels than one subgroup's loops may run";
    // Up to 1/255 where early termination (at transparency 1/255) falls on one side on the GPU
    // and on the other on the host (a pixel or two of this view); a cut ray setup misses half the cube.
    testing::expectImagesMatch("hexahedron_close_up", image, reference, 5e-3, 1e-5);
}

// hotRoomDual in 14 bricks, whose transfer function is transparent below 300.48 K: the bricks
// of cool air hold nothing to see and are left out of the frame (empty_space.h). The same frame
// with a boundary drawn at opacity 0 traverses every brick and adds nothing either, so both
// images are the same.
TEST_F(UnstructuredRendererTest, BricksTheTransferFunctionHidesAreLeftOut) {
    auto traversals = [](const FrameReport& report) {
        return std::count_if(report.passes.begin(), report.passes.end(),
                             [](const graph::PassTiming& p) { return p.name == "tsfsl_traverse"; });
    };
    io::RgbaImage images[2];
    long passes[2];
    for (int withBoundary : {0, 1}) {
        scene::Scene s = scene::loadScene(std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes/hotroom_temperature.json");
        applyOverrides(s, {.width = 64u, .height = 64u});
        s.render.max_cells_per_brick = 1500;
        s.render.depth_layers = 2;
        s.render.boundary.style = withBoundary ? scene::BoundaryStyle::Silhouette : scene::BoundaryStyle::None;
        s.render.boundary.opacity = 0.0f;
        auto renderer = makeRenderer(context(), s);
        passes[withBoundary] = traversals(renderer->renderFrame(images[withBoundary], false));
    }
    EXPECT_GT(passes[0], 0);
    EXPECT_LT(passes[0], passes[1]) << "some bricks hold only air the transfer function hides";
    double coverage = 0.0;
    for (size_t i = 3; i < images[0].pixels.size(); i += 4) coverage += images[0].pixels[i];
    ASSERT_GT(coverage, 0.05) << "the plume must show, or the comparison proves nothing";
    testing::expectImagesMatch("hotroom_hidden_bricks", images[0], images[1], 1e-5, 1e-6);
}

// Five unit cubes one above the other, a unit apart, seen from above (orthographic, 32x32
// over [-0.5, 1.5]^2): the 16 x 16 pixels inside their footprint cross all five, each a depth
// layer of its own, and no pixel centre lies near an edge.
class StackedCubesTest : public testing::GpuTest {
protected:
    static constexpr uint32_t kCubes = 5;
    static constexpr uint32_t kPixelsThroughAll = 16 * 16;

    void SetUp() override {
        testing::GpuTest::SetUp();
        dir_ = std::filesystem::temp_directory_path() / ("facetray_stacked_cubes_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
        std::ofstream vtk(dir_ / "cubes.vtk");
        vtk << "# vtk DataFile Version 3.0\ncubes\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << 8 * kCubes << " float\n";
        for (uint32_t c = 0; c < kCubes; ++c)
            for (int corner : {0, 1, 3, 2, 4, 5, 7, 6})  // VTK's hexahedron order
                vtk << (corner & 1) << " " << ((corner >> 1) & 1) << " " << 2 * c + ((corner >> 2) & 1) << "\n";
        vtk << "CELLS " << kCubes << " " << 9 * kCubes << "\n";
        for (uint32_t c = 0; c < kCubes; ++c) {
            vtk << 8;
            for (uint32_t k = 0; k < 8; ++k) vtk << " " << 8 * c + k;
            vtk << "\n";
        }
        vtk << "CELL_TYPES " << kCubes << "\n";
        for (uint32_t c = 0; c < kCubes; ++c) vtk << "12\n";
        vtk << "POINT_DATA " << 8 * kCubes << "\nSCALARS f float 1\nLOOKUP_TABLE default\n";
        for (uint32_t p = 0; p < 8 * kCubes; ++p) vtk << 0.5 << "\n";
        vtk.close();
        std::ofstream scene(dir_ / "cubes.json");
        scene << R"({"data": {"path": "cubes.vtk", "field": "f"},
                     "camera": {"position": [0.5, 0.5, 20], "focal_point": [0.5, 0.5, 0], "up": [0, 1, 0],
                                "projection": "orthographic", "parallel_scale": 1},
                     "transfer_function": {"range": [0, 1], "opacity": [[0, 0.1], [1, 0.1]], "unit_distance": 1},
                     "render": {"size": [32, 32]}})";
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    scene::Scene scene(uint32_t layers) const {
        scene::Scene s = scene::loadScene(dir_ / "cubes.json");
        s.render.depth_layers = layers;
        return s;
    }
    FrameReport render(uint32_t layers, io::RgbaImage& image) {
        scene::Scene s = scene(layers);
        return makeRenderer(context(), s)->renderFrame(image, false);
    }

    std::filesystem::path dir_;
};

TEST_F(StackedCubesTest, FramesCountTheRaysTheLayerLimitCutShort) {
    io::RgbaImage two, all;
    // After two layers the rays through the footprint meet the third cube.
    const FrameReport cut = render(2, two);
    EXPECT_EQ(cut.raysPastLastLayer, kPixelsThroughAll);
    const std::string warning = depthLayerWarning(cut, scene(2));
    EXPECT_NE(warning.find("256 rays met the mesh again after the last of 2 depth layers"), std::string::npos) << warning;
    const FrameReport whole = render(kCubes, all);
    EXPECT_EQ(whole.raysPastLastLayer, 0u);
    EXPECT_EQ(depthLayerWarning(whole, scene(kCubes)), "");
    // Low quality: half the resolution (8 x 8 pixels in the footprint) and one layer.
    scene::Scene low = scene(kCubes);
    low.render.quality = scene::Quality::Low;
    io::RgbaImage image;
    const FrameReport quick = makeRenderer(context(), low)->renderFrame(image, false);
    EXPECT_EQ(quick.raysPastLastLayer, kPixelsThroughAll / 4);
    EXPECT_NE(depthLayerWarning(quick, low).find("after the one depth layer of render.quality low"), std::string::npos);
    // What the limit cut off: the three cubes behind, in each of those pixels.
    size_t darker = 0;
    for (size_t i = 3; i < all.pixels.size(); i += 4) darker += all.pixels[i] > two.pixels[i] + 0.05f;
    EXPECT_EQ(darker, kPixelsThroughAll);
}

}  // namespace
}  // namespace facetray::job
