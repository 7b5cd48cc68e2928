// The splat overview: the GPU's picture equals the C++ reference's (DOI, cell and point data,
// both cameras); the reference itself blends a lone splat as a Gaussian of its peak opacity,
// lets the nearest splat hide the ones behind it whatever the input order, bins every splat
// into each tile its footprint touches in depth order, and draws DOI 0 in the context style.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "graph/frame_graph.h"
#include "job/renderer.h"
#include "mesh/fields.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "volume/splat_overview.h"
#include "volume/splat_overview_pass.h"

namespace facetray::job {
namespace {

constexpr uint32_t kSize = 48;

std::string splatScene(const std::string& data, const std::string& extra = "") {
    return R"({"data": )" + data +
           R"(, "transfer_function": {"opacity": [[0, 0.1], [1, 0.8]], "unit_distance": 0.5},
               "render": {"background": [0.1, 0.1, 0.15], "method": "splats"})" +
           extra + "}";
}

class SplatRenderTest : public testing::GpuTest {
protected:
    void compare(const std::string& text, const char* name) {
        scene::Scene s = scene::parseScene(text, std::filesystem::path(FACETRAY_SHARED_DATA_DIR) / "scene.json");
        applyOverrides(s, {.width = kSize, .height = kSize});
        auto renderer = makeRenderer(context(), s);
        io::RgbaImage image, reference;
        renderer->renderFrame(image, false);
        renderer->renderReference(reference, 1);
        testing::expectImagesMatch(name, image, reference, 2e-3, 1e-4);
    }
};

TEST_F(SplatRenderTest, GpuMatchesTheReference) {
    compare(splatScene(R"({"path": "hotRoomDual", "field": "T", "time": 500})",
                       R"(, "doi": {"features": [{"criteria": [{"field": "T", "inner": [301, 310], "outer": [300.6, 310]}]}]})"),
            "splats_hotroom_doi");
    compare(splatScene(R"({"path": "gen:poly?cells=3000", "field": "temperature"})",
                       R"(, "camera": {"position": [2, 1.5, 2.5], "focal_point": [0.5, 0.5, 0.5], "projection": "orthographic", "parallel_scale": 0.9})"),
            "splats_poly_point_data_orthographic");
}

TEST_F(SplatRenderTest, OffersTheMeshsTimeStepsAndFieldsWithoutTheMesh) {
    scene::Scene s = scene::parseScene(splatScene(R"({"path": "hotRoomDual", "field": "T", "time": 500})"),
                                       std::filesystem::path(FACETRAY_SHARED_DATA_DIR) / "scene.json");
    applyOverrides(s, {.width = kSize, .height = kSize});
    auto renderer = makeRenderer(context(), s);
    const mesh::FieldCatalog* fields = renderer->meshFields();
    ASSERT_NE(fields, nullptr) << "the viewer would read the mesh again for its widgets";
    EXPECT_GT(fields->timeSteps.size(), 1u);
    EXPECT_NE(fields->findTime("500"), nullptr);
    EXPECT_NE(fields->find("T"), nullptr);
}

// Blue at 0 to red at 1 over [0, 1].
scene::TransferFunction rampTransfer() {
    scene::TransferFunction transfer;
    transfer.s_min = 0.0f;
    transfer.s_max = 1.0f;
    transfer.colors = {{0.0f, glm::vec3(0, 0, 1)}, {1.0f, glm::vec3(1, 0, 0)}};
    return transfer;
}

TEST(SplatOverview, LoneSplatIsAGaussianOfItsPeakOpacity) {
    scene::Camera camera;
    camera.position = {0, 0, 5};
    camera.projection = scene::Projection::Orthographic;
    camera.parallel_scale = 1.0f;
    scene::TransferFunction transfer = rampTransfer();
    transfer.opacity = {{0.0f, 0.1f}, {1.0f, 0.8f}};
    const std::vector<glm::vec4> table = transfer.sampleTable();
    volume::MarchSettings settings;
    settings.step = 0.1f;
    const volume::MarchFrame frame = volume::makeMarchFrame(camera, transfer, settings, table.size(), 32, 32);
    volume::SplatCells cells;
    cells.centres = {glm::vec3(0.0f)};
    cells.radii = {0.25f};
    const volume::SplatBins bins = volume::binSplats(cells, frame.camera, 32, 32, 1.0f);
    ASSERT_EQ(bins.screen.size(), 1u);
    EXPECT_NEAR(bins.screen[0].x, 16.0f, 1e-4f);
    EXPECT_NEAR(bins.screen[0].y, 16.0f, 1e-4f);
    EXPECT_NEAR(bins.screen[0].z, volume::kSplatSigmaPerRadius * 0.25f * 16.0f, 1e-4f);  // 16 pixels per unit
    const volume::SplatStyle style;
    const std::vector<glm::vec2> values = {glm::vec2(0.7f, 1.0f)};
    const volume::AccumulationImage image = volume::renderSplatsReference(bins, values, frame, table, style);
    const float peak = volume::splatColor(0.7f, 1.0f, 0.5f, frame, table, style).a;
    EXPECT_GT(peak, 0.0f);
    const float sigma = bins.screen[0].z;
    for (uint32_t x = 16; x < 32; ++x) {
        const float dx = float(x) + 0.5f - 16.0f, dy = -0.5f;
        const float r2 = (dx * dx + dy * dy) / (sigma * sigma);
        const float expected = r2 > volume::kSplatCutoffSigmas * volume::kSplatCutoffSigmas ? 0.0f : peak * std::exp(-0.5f * r2);
        EXPECT_NEAR(image.at(x, 15).a, expected, 1e-5f) << "pixel " << x;
    }
    // DOI 0: the context's grey and opacity.
    const glm::vec4 context = volume::splatColor(0.7f, 0.0f, 0.5f, frame, table, style);
    EXPECT_EQ(glm::vec3(context), style.contextColor);
    EXPECT_EQ(context.a, style.contextOpacity);
}

TEST(SplatOverview, NearestSplatHidesTheOthersAndTilesListEverySplatInDepthOrder) {
    scene::Camera camera;
    camera.position = {0, 0, 5};
    scene::TransferFunction transfer = rampTransfer();
    transfer.opacity = {{0.0f, 1.0f}, {1.0f, 1.0f}};
    const std::vector<glm::vec4> table = transfer.sampleTable();
    volume::MarchSettings settings;
    settings.step = 0.01f;
    const volume::MarchFrame frame = volume::makeMarchFrame(camera, transfer, settings, table.size(), 64, 64);
    volume::SplatCells cells;
    // Far, near and middle splats on the axis, then a scatter that crosses tile borders.
    cells.centres = {glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 0)};
    cells.radii = {0.3f, 0.3f, 0.3f};
    for (int i = 0; i < 40; ++i) {
        cells.centres.emplace_back(std::sin(1.3f * i), std::cos(0.7f * i), 0.05f * i - 1.0f);
        cells.radii.push_back(0.05f + 0.01f * (i % 7));
    }
    const volume::SplatBins bins = volume::binSplats(cells, frame.camera, 64, 64, 1.0f);
    EXPECT_EQ(bins.cell[0], 1u) << "the nearest splat comes first";
    std::vector<glm::vec2> values(cells.centres.size(), glm::vec2(0.0f, 1.0f));
    values[1] = glm::vec2(1.0f, 1.0f);  // the near splat has the other end of the colour map
    const volume::AccumulationImage image = volume::renderSplatsReference(bins, values, frame, table, {});
    const glm::vec4 nearColor = volume::splatColor(1.0f, 1.0f, 0.6f, frame, table, {});
    ASSERT_GT(nearColor.a, 0.999f);
    const glm::vec4 farColor = volume::splatColor(0.0f, 1.0f, 0.6f, frame, table, {});
    const glm::vec3 centre(image.at(32, 32));
    EXPECT_LT(glm::length(centre - glm::vec3(nearColor)), 0.02f) << "the near splat hides the others";
    EXPECT_GT(glm::length(glm::vec3(nearColor) - glm::vec3(farColor)), 0.1f);
    // Every tile lists, in front-to-back order, exactly the splats whose footprints touch it.
    for (uint32_t ty = 0; ty < bins.tilesY; ++ty)
        for (uint32_t tx = 0; tx < bins.tilesX; ++tx) {
            const size_t tile = size_t(ty) * bins.tilesX + tx;
            const std::vector<uint32_t> listed(bins.tileSplats.begin() + bins.tileStart[tile],
                                               bins.tileSplats.begin() + bins.tileStart[tile + 1]);
            EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end()));
            for (uint32_t i = 0; i < bins.screen.size(); ++i) {
                const glm::vec4 s = bins.screen[i];
                const float reach = volume::kSplatCutoffSigmas * s.z;
                const bool touches = s.x + reach >= float(tx * volume::kSplatTileSize) &&
                                     s.x - reach < float((tx + 1) * volume::kSplatTileSize) &&
                                     s.y + reach >= float(ty * volume::kSplatTileSize) &&
                                     s.y - reach < float((ty + 1) * volume::kSplatTileSize);
                EXPECT_EQ(std::find(listed.begin(), listed.end(), i) != listed.end(), touches)
                    << "splat " << i << " tile " << tx << "," << ty;
            }
        }
}

// A tile listing more splats than one invocation may loop over on llvmpipe (65535 iterations
// of all its loops): 70,000 small faint splats at one spot in front of a large opaque one.
// Every pixel of the tile loops over the whole list (most of the small splats miss it), so
// the list is blended in chunks of dispatches; cut short, the tile would lack the opaque
// splat that its neighbours show.
TEST_F(SplatRenderTest, ATileOfMoreSplatsThanOneLoopMayRunMatchesTheReference) {
    constexpr uint32_t kSide = 32, kFaint = 70000;
    scene::Camera camera;
    camera.position = {0, 0, 5};
    camera.projection = scene::Projection::Orthographic;
    camera.parallel_scale = 1.0f;  // 16 pixels per unit
    scene::TransferFunction transfer = rampTransfer();
    transfer.opacity = {{0.0f, 1.0f}, {1.0f, 1.0f}};
    const std::vector<glm::vec4> table = transfer.sampleTable();
    const volume::MarchFrame frame = volume::makeMarchFrame(camera, transfer, {}, table.size(), kSide, kSide);
    volume::SplatCells cells;
    std::vector<glm::vec2> values;
    for (uint32_t i = 0; i < kFaint; ++i) {
        // Around pixel (8, 8), the middle of tile 0, from z = 1 towards the eye.
        cells.centres.emplace_back(-0.5f + 1e-3f * float(i % 7), 0.5f - 1e-3f * float(i % 5), 1.0f + 1e-5f * float(i));
        cells.radii.push_back(1e-3f);
        values.emplace_back(0.0f, 0.0f);  // DOI 0: the context's faint grey
    }
    cells.centres.emplace_back(-0.5f, 0.5f, -1.0f);
    cells.radii.push_back(0.42f);  // sigma 4 pixels: reaches into the tiles beside
    values.emplace_back(1.0f, 1.0f);
    const volume::SplatStyle style;
    const volume::SplatBins bins = volume::binSplats(cells, frame.camera, kSide, kSide, 1.0f);
    ASSERT_GT(bins.tileStart[1] - bins.tileStart[0], 65535u) << "tile 0 must list more splats than one loop may run";

    volume::SplatPipelines pipelines(context());
    volume::DeviceSplats device(context(), bins, values);
    volume::VolumeFrameResources resources(context());
    resources.update(frame, table);
    gpu::Image accumulation(context(), kSide, kSide, VK_FORMAT_R32G32B32A32_SFLOAT);
    graph::FrameGraph graph;
    graph.markOutput(volume::addSplatOverview(graph, pipelines, resources, device, style,
                                              graph.importImage("accumulation", accumulation), kSide, kSide));
    graph::ResourcePool pool(context());
    graph.execute(context(), pool);
    io::RgbaImage image{kSide, kSide, std::vector<float>(size_t(kSide) * kSide * 4)};
    const std::vector<std::byte> texels = accumulation.download();
    std::memcpy(image.pixels.data(), texels.data(), image.pixels.size() * sizeof(float));

    io::RgbaImage expected{kSide, kSide, {}};
    for (const glm::vec4& p : volume::renderSplatsReference(bins, values, frame, table, style).pixels)
        expected.pixels.insert(expected.pixels.end(), {p.r, p.g, p.b, p.a});
    ASSERT_GT(expected.pixels[4 * (8 * kSide + 5)], 0.5f) << "the opaque splat's red shows in tile 0";
    testing::expectImagesMatch("splats_crowded_tile", image, expected, 2e-3, 1e-4);
}

TEST(SplatScenes, RefusesWhatTheOverviewCannotDraw) {
    auto error = [](const std::string& render) {
        try {
            scene::parseScene(R"({"data": {"path": "gen:hexbox"}, "render": )" + render + "}", "s.json");
        } catch (const scene::SceneError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error(R"({"method": "points"})").find("render.method"), std::string::npos);
    EXPECT_NE(error(R"({"splats": {"radius_scale": 0}})").find("render.splats.radius_scale"), std::string::npos);
    EXPECT_NE(error(R"({"splats": {"context_colour": [1, 1, 1]}})").find("context_colour"), std::string::npos);
}

}  // namespace
}  // namespace facetray::job
