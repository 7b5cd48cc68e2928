// Frame after frame a renderer's memory stays put, as the viewer needs over an hour of
// redraws. lavapipe compiles a shader again for every dispatch whose branches read push
// constants or uniform buffers, and keeps what it compiled (gpu/compute_pipeline.h): the
// structured marcher grew the resident set by 28.6 MB in these 100 frames, parallel
// coordinates by 3.2 MB, before their parameters moved to storage buffers.
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "job/renderer.h"
#include "support/gpu_test.h"
#include "support/project_scene.h"

namespace facetray::job {
namespace {

// The process's resident set in KiB (VmRSS of /proc/self/status).
long residentKib() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}

class RepeatedFramesTest : public testing::GpuTest {
protected:
    // 100 frames after 10 warm-up frames may grow the resident set by less than 3 MiB.
    void expectSteadyMemory(const std::string& name, const std::optional<std::string>& data = std::nullopt) {
        scene::Scene scene = testing::projectScene(name, data, 16, 16);
        std::unique_ptr<Renderer> renderer = makeRenderer(context(), scene);
        io::RgbaImage image;
        for (int i = 0; i < 10; ++i) renderer->renderFrame(image, false);
        const long before = residentKib();
        ASSERT_GT(before, 0) << "no VmRSS in /proc/self/status";
        for (int i = 0; i < 100; ++i) renderer->renderFrame(image, false);
        EXPECT_LT(residentKib() - before, 3 * 1024) << name << ": resident set grew from " << before << " KiB to " << residentKib() << " KiB";
    }
};

TEST_F(RepeatedFramesTest, StructuredVolume) { expectSteadyMemory("marschner_lobb.json"); }

TEST_F(RepeatedFramesTest, PolyhedralMesh) { expectSteadyMemory("gen_poly.json", "gen:poly?cells=3000"); }

TEST_F(RepeatedFramesTest, SplatOverview) { expectSteadyMemory("hotroom_splat_overview.json"); }

TEST_F(RepeatedFramesTest, ParallelCoordinates) { expectSteadyMemory("lines_parallel.json"); }

}  // namespace
}  // namespace facetray::job
