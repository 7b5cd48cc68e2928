// `mpirun -np K facetray render` on localhost (docs/architecture.md, "Rendering with MPI"):
// the composited image of 2 and 4 ranks equals the one-process render within tolerance, on a
// generated polyhedral mesh (generated whole and cut on every rank) and on the hot-room case
// (each rank reads its part alone, framed by the whole case's bounds and field range where
// the scene leaves camera and range open); -np 1 renders exactly as no mpirun; the report
// holds every rank; a rank that cannot load its part, or a case whose faces file is cut short,
// stops every rank, with its error printed once and a nonzero exit, and no hang (every run
// is under `timeout`).
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/image_compare.h"
#include "support/run_facetray.h"

namespace {

using facetray::testing::CommandResult;

constexpr const char* kPolyScene =
    R"({"data": {"path": "gen:poly?cells=3000&seed=3"}, "render": {"size": [48, 48], "max_cells_per_brick": 400}})";

// Bricks of other boxes than the one-process run's (each rank bricks its own part) change where
// float rounding falls; no pixel may move by a step of the 8-bit image.
constexpr double kOneByteStep = 1.0 / 255.0;

std::filesystem::path hotRoomDual() { return std::filesystem::path(FACETRAY_SHARED_DATA_DIR) / "hotRoomDual"; }

class MpiRenderTest : public ::testing::Test {
protected:
    void SetUp() override {
        // mpirun refuses root without these (CI containers run as root); two cores, four ranks.
        setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
        setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
        setenv("FACETRAY_QUIET", "1", 0);
        dir_ = facetray::testing::testOutputDir() / ("mpi_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    std::string writeScene(const std::string& json) {
        const auto path = dir_ / "scene.json";
        std::ofstream(path) << json;
        return path.string();
    }
    // One launch of `mpirun` with the given application contexts (":"-separated for MPMD),
    // killed after 120 s: a hang fails the test (status 124) instead of stalling the suite.
    static CommandResult mpirun(const std::string& contexts) {
        return facetray::testing::runCommand(std::string("timeout 120 ") + FACETRAY_MPIRUN +
                                             " --oversubscribe -x VK_ICD_FILENAMES -x XDG_RUNTIME_DIR"
                                             " -x FACETRAY_VALIDATION -x FACETRAY_QUIET " + contexts);
    }
    static std::string ranks(int count, const std::string& arguments) {
        return "-np " + std::to_string(count) + " " + FACETRAY_BINARY + " " + arguments;
    }
    // Renders `scene` in one process and on 2 and 4 ranks; the images must agree.
    // meshRead: how every rank is to read the mesh ("part" or "whole").
    void expectRanksMatchOneProcess(const std::string& scene, const std::string& extra, double maxError, double meanError,
                                    const std::string& meshRead) {
        const auto one = dir_ / "one.exr";
        CommandResult single = facetray::testing::runFacetray("render " + scene + " -o " + one.string() + extra);
        ASSERT_EQ(single.status, 0) << single.output;
        const facetray::io::RgbaImage expected = facetray::io::readImage(one);
        for (int count : {2, 4}) {
            const auto out = dir_ / ("ranks" + std::to_string(count) + ".exr");
            const auto timing = dir_ / ("ranks" + std::to_string(count) + ".json");
            CommandResult run = mpirun(ranks(count, "render " + scene + " -o " + out.string() + " --timing " +
                                                        timing.string() + extra));
            ASSERT_EQ(run.status, 0) << run.output;
            facetray::testing::expectImagesMatch(dir_.filename().string() + "_" + std::to_string(count), facetray::io::readImage(out),
                                                 expected, maxError, meanError);
            const nlohmann::json report = nlohmann::json::parse(std::ifstream(timing));
            ASSERT_EQ(report["ranks"].size(), size_t(count)) << report.dump(2);
            std::vector<bool> positions(count, false);
            uint64_t owned = 0;
            for (int r = 0; r < count; ++r) {
                const auto& rank = report["ranks"][r];
                EXPECT_EQ(rank["rank"], r);
                positions.at(rank["view_position"].get<size_t>()) = true;
                owned += rank["cells_owned"].get<uint64_t>();
                EXPECT_GT(rank["peak_rss_bytes"].get<uint64_t>(), 0u);
                EXPECT_EQ(rank["mesh_read"], meshRead);
                EXPECT_EQ(rank["read_peak_bytes"].get<uint64_t>() > 0, meshRead == "part");
                EXPECT_FALSE(rank["passes"].empty());
            }
            EXPECT_EQ(std::count(positions.begin(), positions.end(), true), count) << "view positions are not a permutation";
            EXPECT_GT(owned, 0u);
            EXPECT_GE(report["compositing_ms"].get<double>(), 0.0);
            EXPECT_TRUE(report.contains("passes") && report.contains("memory") && report.contains("frame_ms"));
        }
    }
    std::filesystem::path dir_;
};

TEST_F(MpiRenderTest, TwoAndFourRanksMatchOneProcessOnAGeneratedPolyhedralMesh) {
    expectRanksMatchOneProcess(writeScene(kPolyScene), "", kOneByteStep, 1e-4, "whole");
}

TEST_F(MpiRenderTest, TwoAndFourRanksMatchOneProcessOnTheHotRoom) {
    const std::string scene = std::string(FACETRAY_SOURCE_DIR) + "/scenes/hotroom_temperature.json";
    expectRanksMatchOneProcess(scene, " --size 64x64", kOneByteStep, 1e-4, "part");
}

TEST_F(MpiRenderTest, TwoAndFourRanksReadingTheirPartsFrameTheHotRoomAsOneProcess) {
    const std::string scene = writeScene(R"({"data": {"path": ")" + hotRoomDual().string() +
                                         R"(", "field": "T", "time": 500}, "render": {"size": [48, 48]}})");
    expectRanksMatchOneProcess(scene, "", kOneByteStep, 1e-4, "part");
}

TEST_F(MpiRenderTest, ACaseWithATruncatedFacesFileStopsEveryRankWithTheReadersErrorOnce) {
    namespace fs = std::filesystem;
    const fs::path copy = dir_ / "case";
    fs::create_directories(copy / "constant");
    fs::copy(hotRoomDual() / "constant" / "polyMesh", copy / "constant" / "polyMesh");
    fs::create_directories(copy / "500");
    fs::copy_file(hotRoomDual() / "500" / "T", copy / "500" / "T");
    const fs::path faces = copy / "constant" / "polyMesh" / "faces";
    fs::resize_file(faces, fs::file_size(faces) / 2);
    const std::string scene = writeScene(R"({"data": {"path": ")" + copy.string() + R"(", "field": "T"}, "render": {"size": [16, 16]}})");
    const auto out = dir_ / "out.exr";
    CommandResult run = mpirun(ranks(2, "render " + scene + " -o " + out.string()));
    EXPECT_NE(run.status, 0) << run.output;
    EXPECT_NE(run.status, 124) << "the ranks hung: " << run.output;
    const size_t first = run.output.find("facetray: ranks 0-1 of 2: " + faces.string() + ":");
    EXPECT_NE(first, std::string::npos) << run.output;
    EXPECT_NE(run.output.find("(is it truncated?)", first), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("facetray:", first + 1), std::string::npos) << "printed more than once: " << run.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(MpiRenderTest, OneRankRendersExactlyAsNoMpirun) {
    const std::string scene = writeScene(kPolyScene);
    CommandResult plain = facetray::testing::runFacetray("render " + scene + " -o " + (dir_ / "plain.exr").string());
    ASSERT_EQ(plain.status, 0) << plain.output;
    CommandResult one = mpirun(ranks(1, "render " + scene + " -o " + (dir_ / "one.exr").string()));
    ASSERT_EQ(one.status, 0) << one.output;
    EXPECT_EQ(facetray::io::readImage(dir_ / "plain.exr").pixels, facetray::io::readImage(dir_ / "one.exr").pixels);
}

TEST_F(MpiRenderTest, ARankThatCannotLoadItsPartStopsEveryRankWithItsErrorOnce) {
    const std::string scene = writeScene(kPolyScene);
    const auto out = dir_ / "out.exr";
    const std::string good = "render " + scene + " -o " + out.string();
    // Ranks 0, 1 and 3 find their data; rank 2 is given a case that is not there.
    CommandResult run = mpirun(ranks(2, good) + " : " + ranks(1, good + " --data " + (dir_ / "missing_case").string()) +
                               " : " + ranks(1, good));
    EXPECT_NE(run.status, 0) << run.output;
    EXPECT_NE(run.status, 124) << "the ranks hung: " << run.output;
    const std::string expected = "facetray: rank 2 of 4: " + (dir_ / "missing_case").string() + ": no such file or directory";
    const size_t first = run.output.find(expected);
    EXPECT_NE(first, std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("facetray:", first + 1), std::string::npos) << "printed more than once: " << run.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(MpiRenderTest, AnErrorOfEveryRankIsPrintedOnceWithTheRanks) {
    // Maximum intensity is a maximum, not "over": refused on several ranks, by every rank.
    const std::string scene = writeScene(
        R"({"data": {"path": "gen:poly?cells=2000"}, "render": {"size": [16, 16], "mode": "mip"}})");
    const auto out = dir_ / "out.png";
    CommandResult run = mpirun(ranks(2, "render " + scene + " -o " + out.string()));
    EXPECT_NE(run.status, 0) << run.output;
    EXPECT_NE(run.status, 124) << "the ranks hung: " << run.output;
    const size_t first = run.output.find("facetray: ranks 0-1 of 2: render.mode \"mip\" (maximum intensity) is not composited");
    EXPECT_NE(first, std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("facetray:", first + 1), std::string::npos) << "printed more than once: " << run.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
