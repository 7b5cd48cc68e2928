// The command line as scripts see it: bad input gives one clear sentence on stderr
// naming the file and what is wrong, exit status 1, and no output file.
#include <array>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/image_compare.h"
#include "support/run_facetray.h"

namespace {

using facetray::testing::CommandResult;
using facetray::testing::runFacetray;

class CommandLineTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = facetray::testing::testOutputDir() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    std::string writeScene(const std::string& json) {
        auto path = dir_ / "scene.json";
        std::ofstream(path) << json;
        return path.string();
    }
    // Runs render on the scene; expects failure with every fragment in the message.
    void expectRenderFails(const std::string& scene, std::initializer_list<std::string> fragments,
                           const std::string& output = "out.png") {
        auto out = dir_ / output;
        CommandResult run = runFacetray("render " + scene + " -o " + out.string());
        EXPECT_EQ(run.status, 1) << run.output;
        for (const auto& f : fragments) EXPECT_NE(run.output.find(f), std::string::npos) << "missing '" << f << "' in: " << run.output;
        EXPECT_FALSE(std::filesystem::exists(out)) << "a failed render left " << out;
        for (const auto& entry : std::filesystem::directory_iterator(dir_))
            EXPECT_EQ(entry.path().string().find(".partial-"), std::string::npos) << "left behind " << entry.path();
    }
    std::filesystem::path dir_;
};

const char* kGoodData = R"("data": {"path": "gen:marschner_lobb?size=8"})";

TEST_F(CommandLineTest, RenderWritesTheImageAndReport) {
    auto scene = writeScene(std::string("{") + kGoodData + R"(, "render": {"size": [16, 12]}})");
    CommandResult run = runFacetray("render " + scene + " -o " + (dir_ / "out.exr").string() + " --timing " +
                          (dir_ / "t.json").string() + " --dump " + (dir_ / "dump").string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("out.exr"), std::string::npos);
    auto image = facetray::io::readImage(dir_ / "out.exr");
    EXPECT_EQ(image.width, 16u);
    EXPECT_EQ(image.height, 12u);
    std::ifstream report(dir_ / "t.json");
    std::string text((std::istreambuf_iterator<char>(report)), {});
    EXPECT_NE(text.find("\"march_structured\""), std::string::npos) << text;
    EXPECT_TRUE(std::filesystem::exists(dir_ / "dump" / "march_structured.accumulation.exr"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "dump" / "finish_composite.color.exr"));
}

// A mesh's frame graph holds two-channel (ray interval) and unsigned (entry face) images.
TEST_F(CommandLineTest, DumpWritesEveryImageOfAMeshFrame) {
    auto scene = writeScene(R"({"data": {"path": "gen:hexbox?nx=3&ny=3&nz=3"}, "render": {"size": [12, 10]}})");
    CommandResult run = runFacetray("render " + scene + " -o " + (dir_ / "out.exr").string() + " --dump " +
                                    (dir_ / "dump").string());
    ASSERT_EQ(run.status, 0) << run.output;
    const auto interval = facetray::io::readImage(dir_ / "dump" / "ray_interval_clear.ray_interval.exr");
    EXPECT_EQ(interval.width, 12u);
    EXPECT_EQ(interval.height, 10u);
    EXPECT_TRUE(std::filesystem::exists(dir_ / "dump" / "ray_setup_face.entry_face.exr"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "dump" / "tsfsl_traverse.accumulation.exr"));
}

// hotRoomDual's p_rgh is 100070 in every cell at time 100: the fitted transfer range cannot
// tell values apart, and the image shows nothing; the user is told why.
TEST_F(CommandLineTest, AConstantFieldIsWarnedOf) {
    const std::string scene = std::string(FACETRAY_SOURCE_DIR) + "/scenes/hotroom_temperature.json";
    CommandResult run = runFacetray("render " + scene + " --field p_rgh --time 100 --size 16x16 -o " +
                                    (dir_ / "o.png").string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("hotRoomDual: field 'p_rgh' is 100070 everywhere at time 100"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("facetray: warning: "), std::string::npos) << run.output;
    run = runFacetray("render " + scene + " --size 16x16 -o " + (dir_ / "o.png").string());
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(run.output.find("warning"), std::string::npos) << "temperature varies: " << run.output;
}

TEST_F(CommandLineTest, SizeOverrideIsApplied) {
    auto scene = writeScene(std::string("{") + kGoodData + "}");
    CommandResult run = runFacetray("render " + scene + " -o " + (dir_ / "o.png").string() + " --size 20x10");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(facetray::io::readImage(dir_ / "o.png").width, 20u);
}

TEST_F(CommandLineTest, MissingSceneFile) { expectRenderFails((dir_ / "nope.json").string(), {"nope.json", "cannot open"}); }

TEST_F(CommandLineTest, InvalidJson) { expectRenderFails(writeScene("{\"data\": "), {"scene.json", "not valid JSON"}); }

TEST_F(CommandLineTest, UnknownKey) {
    expectRenderFails(writeScene(std::string("{") + kGoodData + R"(, "camera": {"fov": 30}})"), {"scene.json", "camera.fov", "not a known"});
}

TEST_F(CommandLineTest, WrongType) {
    expectRenderFails(writeScene(std::string("{") + kGoodData + R"(, "camera": {"fov_deg": "wide"}})"), {"camera.fov_deg", "number"});
}

TEST_F(CommandLineTest, MissingData) { expectRenderFails(writeScene(R"({"render": {}})"), {"scene.json", "data"}); }

TEST_F(CommandLineTest, MissingDataFile) {
    expectRenderFails(writeScene(R"({"data": {"path": "absent.nrrd"}})"), {"absent.nrrd"});
}

TEST_F(CommandLineTest, BadTransferFunction) {
    expectRenderFails(writeScene(std::string("{") + kGoodData + R"(, "transfer_function": {"opacity": [[0.5, 0.1], [0.2, 0.3]]}})"),
                      {"transfer_function"});
}

TEST_F(CommandLineTest, BadSize) {
    expectRenderFails(writeScene(std::string("{") + kGoodData + R"(, "render": {"size": [0, 10]}})"), {"render.size"});
}

TEST_F(CommandLineTest, BadOutputExtension) {
    expectRenderFails(writeScene(std::string("{") + kGoodData + "}"), {"out.jpg", ".png or .exr"}, "out.jpg");
}

TEST_F(CommandLineTest, BadGeneratorParameter) {
    expectRenderFails(writeScene(R"({"data": {"path": "gen:marschner_lobb?size=1"}})"), {"size"});
    expectRenderFails(writeScene(R"({"data": {"path": "gen:marschner_lobb?sise=8"}})"), {"sise"});
}

TEST_F(CommandLineTest, InfoReportsTheKeysOfDesign) {
    CommandResult run = runFacetray("info 'gen:poly?cells=300' --json");
    ASSERT_EQ(run.status, 0) << run.output;
    for (const char* key : {"\"cells\"", "\"faces\"", "\"boundary_faces\"", "\"points\"", "\"cell_types\"", "\"polyhedron\"",
                            "\"max_faces_per_cell\"", "\"max_vertices_per_face\"", "\"tet_equivalent\"", "\"bricks\"",
                            "\"tsfsl_bytes\"", "\"tetrahedron_table_bytes\"", "\"bytes_per_cell\"",
                            "\"bytes_per_tet_equivalent\""})
        EXPECT_NE(run.output.find(key), std::string::npos) << key;
    // Derived fields are listed with the stored ones.
    const nlohmann::json info = nlohmann::json::parse(run.output.substr(run.output.find('{'), run.output.rfind('}') - run.output.find('{') + 1));
    bool lambda2 = false, stored = false;
    for (const auto& field : info["fields"]) {
        lambda2 = lambda2 || (field["name"] == "lambda2(velocity)" && field["derived"] == true);
        stored = stored || (field["name"] == "velocity" && field["derived"] == false);
    }
    EXPECT_TRUE(lambda2 && stored) << info["fields"].dump();
}

TEST_F(CommandLineTest, InfoOnAMissingMesh) {
    CommandResult run = runFacetray("info " + (dir_ / "no_case").string());
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.output.find("no_case"), std::string::npos) << run.output;
}

TEST_F(CommandLineTest, ExportBoundaryWritesGlb) {
    const auto out = dir_ / "boundary.glb";
    CommandResult run = runFacetray("export-boundary 'gen:hexbox?nx=3&ny=3&nz=3' -o " + out.string() + " --field temperature");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("108 triangles"), std::string::npos) << run.output;  // 6 sides x 9 quads x 2
    EXPECT_TRUE(std::filesystem::exists(out));
    CommandResult bad = runFacetray("export-boundary gen:hexbox -o " + (dir_ / "b.glb").string() + " --field nope");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.output.find("nope"), std::string::npos) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "b.glb"));
}

TEST_F(CommandLineTest, HelpTellsEveryVerb) {
    CommandResult run = runFacetray("--help");
    EXPECT_EQ(run.status, 0);
    for (const char* verb : {"render", "bench", "info", "export-boundary"}) EXPECT_NE(run.output.find(verb), std::string::npos) << run.output;
    CommandResult render = runFacetray("render --help");
    for (const char* option : {"--output", "--timing", "--dump", "--data", "--field", "--time", "--size", "--gpu-budget"})
        EXPECT_NE(render.output.find(option), std::string::npos) << option;
    EXPECT_NE(runFacetray("bench --help").output.find("--gpu-budget"), std::string::npos);
}

TEST_F(CommandLineTest, GpuBudgetReachesTheMemoryReport) {
    auto scene = writeScene(R"({"data": {"path": "gen:poly?cells=6000&seed=2"},
                                "render": {"size": [16, 16], "max_cells_per_brick": 1500}})");
    CommandResult run = runFacetray("render " + scene + " -o " + (dir_ / "o.png").string() + " --gpu-budget 2.5 --timing " +
                                    (dir_ / "t.json").string());
    ASSERT_EQ(run.status, 0) << run.output;
    std::ifstream report(dir_ / "t.json");
    const std::string text((std::istreambuf_iterator<char>(report)), {});
    EXPECT_NE(text.find("\"budget_bytes\": 2621440"), std::string::npos) << text;
    EXPECT_EQ(text.find("\"structured\": 0,"), std::string::npos) << "2.5 MiB cannot hold every brick's cells: " << text;
    CommandResult tooSmall = runFacetray("render " + scene + " -o " + (dir_ / "p.png").string() + " --gpu-budget 0.1");
    EXPECT_EQ(tooSmall.status, 1);
    EXPECT_NE(tooSmall.output.find("holds not even the coarsest form"), std::string::npos) << tooSmall.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "p.png"));
    CommandResult negative = runFacetray("render " + scene + " -o " + (dir_ / "q.png").string() + " --gpu-budget=-3");
    EXPECT_NE(negative.status, 0);
    EXPECT_NE(negative.output.find("--gpu-budget"), std::string::npos) << negative.output;
}

}  // namespace
