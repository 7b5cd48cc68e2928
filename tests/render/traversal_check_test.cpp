// The traversal check counts failure markers per brick and layer, and the host turns a
// non-zero count into an error naming the brick, the kinds of failure and a failed pixel; it
// marks the tiles of the rays that go on to the next layer.
#include <cstring>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "volume/traversal_check_pass.h"
#include "volume/unstructured_params.h"
#include "volume/unstructured_reference.h"

namespace facetray::volume {
namespace {

class TraversalCheckTest : public testing::GpuTest {};

TEST_F(TraversalCheckTest, CountsFailureMarkersPerSlot) {
    constexpr uint32_t w = 13, h = 7;
    std::vector<uint32_t> depths(w * h, 0x3F800000u);  // 1.0f: ordinary exits
    depths[5] = kStepLimitExceeded;
    depths[40] = kExitNotFound;
    depths[41] = kExitNotFound;
    depths[60] = kNoFurtherLayer;  // done, not a failure
    gpu::Image exitDepth(context(), w, h, VK_FORMAT_R32_UINT);
    exitDepth.upload(std::as_bytes(std::span(depths)));
    gpu::Buffer counters(context(), 6 * kTraversalCheckWords * sizeof(uint32_t));
    {
        TraversalCheckPipeline pipeline(context());
        graph::ResourcePool pool(context());
        graph::FrameGraph graph;
        auto image = graph.importImage("exit_depth", exitDepth);
        auto failures = addClearTraversalFailures(graph, graph.importBuffer("failures", counters));
        failures = addTraversalCheck(graph, pipeline, image, failures, 4, wholeImage(w, h), w, h).failures;
        // Rows 1 to 6 only: pixel 5 (row 0) is outside the rectangle a traversal dispatched.
        failures =
            addTraversalCheck(graph, pipeline, image, failures, 5, PixelRect{0, 1, int32_t(w) - 1, int32_t(h) - 1}, w, h)
                .failures;
        graph.execute(context(), pool);
    }
    const std::vector<uint32_t> counts = counters.download<uint32_t>();
    ASSERT_EQ(counts.size(), 6 * kTraversalCheckWords);
    for (uint32_t slot = 0; slot < 4; ++slot) EXPECT_EQ(counts[slot * kTraversalCheckWords], 0u) << slot;
    const uint32_t* four = &counts[4 * kTraversalCheckWords];
    const uint32_t* five = &counts[5 * kTraversalCheckWords];
    EXPECT_EQ(four[0], 3u);
    EXPECT_EQ(four[1], 1u);  // pixel 5: the step limit
    EXPECT_EQ(five[0], 2u);
    EXPECT_EQ(five[1], 0u);
    // One of the failed pixels, as x | y << 16: 40 and 41 are (1, 3) and (2, 3).
    EXPECT_TRUE(five[2] == (1u | 3u << 16) || five[2] == (2u | 3u << 16)) << std::hex << five[2];
    try {
        reportTraversalFailures(counts, 3);
        FAIL() << "failures were not reported";
    } catch (const TraversalError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("brick 1, depth layer 1"), std::string::npos) << message;
        EXPECT_NE(message.find("3 rays (2 found no exit"), std::string::npos) << message;
        EXPECT_NE(message.find("1 exceeded the step limit"), std::string::npos) << message;
        EXPECT_NE(message.find("one at pixel ("), std::string::npos) << message;
    }
    EXPECT_NO_THROW(reportTraversalFailures(std::vector<uint32_t>(6 * kTraversalCheckWords, 0), 3));
}

TEST_F(TraversalCheckTest, MarksTheTilesOfRaysThatGoOn) {
    constexpr uint32_t w = 20, h = 9;  // 3 x 2 tiles of 8 x 8, the last ones partial
    std::vector<uint32_t> depths(w * h, kNoFurtherLayer);
    depths[8 * w + 17] = 0x3F800000u;  // 1.0f: goes on, in tile (2, 1)
    depths[2 * w + 3] = kExitNotFound;  // failed: does not
    depths[0 * w + 9] = 0x7F800000u;    // +infinity: does not either
    gpu::Image exitDepth(context(), w, h, VK_FORMAT_R32_UINT);
    exitDepth.upload(std::as_bytes(std::span(depths)));
    gpu::Buffer counters(context(), kTraversalCheckWords * sizeof(uint32_t));
    std::vector<uint32_t> tiles;
    {
        TraversalCheckPipeline pipeline(context());
        graph::ResourcePool pool(context());
        graph::FrameGraph graph;
        auto failures = addClearTraversalFailures(graph, graph.importBuffer("failures", counters));
        const TraversalCheckImages out = addTraversalCheck(graph, pipeline, graph.importImage("exit_depth", exitDepth),
                                                           failures, 0, wholeImage(w, h), w, h);
        graph.markOutput(out.nextLayerTiles);
        graph::ExecuteOptions options;
        options.dumpImages = true;
        for (const graph::DumpedImage& d : graph.execute(context(), pool, options).dumps)
            if (d.resource == "next_layer_tiles") {
                tiles.resize(d.texels.size() / sizeof(uint32_t));
                std::memcpy(tiles.data(), d.texels.data(), d.texels.size());
            }
    }
    ASSERT_EQ(tiles.size(), 6u);
    EXPECT_EQ(tiles, (std::vector<uint32_t>{0, 0, 0, 0, 0, 1}));
}

}  // namespace
}  // namespace facetray::volume
