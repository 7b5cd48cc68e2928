// The state a failed ray records (traversal_failure.h): the words round trip, the reference
// records where its ray failed, the GPU traversal records a ray that the reference, replayed
// from the record alone, fails with in exactly the same state, and loops the driver cuts
// short are reported.
#include <algorithm>
#include <bit>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "graph/frame_graph.h"
#include "mesh/bricks/bricked_mesh.h"
#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/traversal.h"
#include "ray_setup/ray_setup_support.h"
#include "support/gpu_test.h"
#include "tsfsl/test_meshes.h"
#include "unstructured/single_ray_gpu.h"
#include "unstructured/unstructured_support.h"
#include "volume/ray_setup_pass.h"
#include "volume/structured_march_pass.h"
#include "volume/surface_pass.h"
#include "volume/traversal_check_pass.h"
#include "volume/traversal_failure.h"
#include "volume/unstructured_reference.h"
#include "volume/unstructured_traversal_pass.h"

namespace facetray::unstructured_test {
namespace {

using volume::SamplingMode;

TEST(TraversalFailure, WordsRoundTripAndTheDescriptionNamesEveryBit) {
    volume::TraversalFailure f;
    f.pixelX = 113;
    f.pixelY = 367;
    f.marker = volume::kStepLimitExceeded;
    f.steps = 4711;
    f.entryFace = 0x40001234u;
    f.entryDepth = std::bit_cast<uint32_t>(2.5f);
    f.origin = {0.1f, -0.2f, 3.0f};
    f.direction = {0.6f, 0.0f, -0.8f};
    f.interval = {0.0f, std::numeric_limits<float>::infinity()};
    f.tCurrent = 2.75f;
    f.cell = 0x00000042u;
    f.recent.fill(volume::kNoFace);
    f.recent[0] = 0x42u;
    f.recent[1] = 0x1234u;
    f.accumulation = {0.25f, 0.5f, 0.125f, 0.75f};
    const auto words = volume::toWords(f);
    EXPECT_EQ(volume::toWords(volume::traversalFailureFromWords(words)), words);
    const std::string text = volume::describe(f);
    for (const char* part : {"pixel (113, 367): the step limit exceeded after 4711 steps", "0x40001234", "0x3f19999a",
                             "entered through faces 0x00000042 0x00001234;"})
        EXPECT_NE(text.find(part), std::string::npos) << part << " in " << text;
    EXPECT_NE(text.find("in the cell of face 0x00000042 at t"), std::string::npos) << text;
    // Walking a brick of tetrahedra, a ray knows its cell by index.
    f.cell = volume::kTetrahedronCellBit | 1234u;
    EXPECT_NE(volume::describe(f).find("in tetrahedron 1234 at t"), std::string::npos) << volume::describe(f);
    EXPECT_THROW(volume::traversalFailureFromWords(std::span(words).first(5)), std::invalid_argument);
}

// A 2 x 2 x 1 block, the view along z onto it, and an entry face of cell 0 (x, y < 1), which
// rays through the other cells never cross: they find no exit face from it.
struct Block {
    mesh::bricks::BrickedMesh bricked;
    volume::BrickValues values;
    volume::UnstructuredSampling sampling{SamplingMode::Linear, 0.0f};
    FrameSetup setup;
    uint32_t cellZeroFace = 0;  // face reference: cell 0 behind its first face
};

Block block(uint32_t size) {
    const mesh::Mesh mesh = tsfsl_test::hexBlock(2, 2, 1);
    Block b{mesh::bricks::buildBricks(mesh, 64), {}, {}, {}, 0};
    EXPECT_EQ(b.bricked.bricks.size(), 1u);
    const mesh::bricks::Brick& brick = b.bricked.bricks[0];
    for (uint32_t v = 0; v < brick.tsfsl.pointCount; ++v) b.values.push_back(volume::VertexValue(0.1f * float(v % 7), 1.0f));
    const scene::Camera camera =
        ray_setup_test::viewOf(mesh::meshBounds(mesh), {0.0f, 0.0f, 1.0f}, scene::Projection::Orthographic);
    b.setup = makeFrame(camera, rampTransfer(0.1f, 1.0f), 0.05f, volume::MarchMode::EmissionAbsorption, size);
    const auto local = std::find(brick.globalCells.begin(), brick.globalCells.end(), 0u);
    EXPECT_NE(local, brick.globalCells.end());
    b.cellZeroFace = volume::faceReference(brick.tsfsl.cellAddress[size_t(local - brick.globalCells.begin())], true);
    return b;
}

volume::UnstructuredBrickView viewOf(const Block& b) {
    const mesh::bricks::Brick& brick = b.bricked.bricks[0];
    return volume::brickView(brick, b.values, b.sampling);
}

// The pixels, row-major, whose rays cross only the cell opposite cell 0 (x, y in (1, 2)).
std::vector<glm::uvec2> pixelsMissingCellZero(const Block& b, uint32_t size) {
    std::vector<glm::uvec2> pixels;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const glm::vec3 o = scene::packedCameraRay(b.setup.frame.camera, x, y).origin;
            if (o.x > 1.05f && o.x < 1.95f && o.y > 1.05f && o.y < 1.95f) pixels.push_back({x, y});
        }
    return pixels;
}

TEST(TraversalFailure, TraverseLayerReturnsTheFailedRayOfTheLowestPixel) {
    constexpr uint32_t kSize = 8;
    const Block b = block(kSize);
    const std::vector<glm::uvec2> pixels = pixelsMissingCellZero(b, kSize);
    ASSERT_GE(pixels.size(), 4u);
    // The first of them and one in the row below (rows alternate between the two threads).
    const glm::uvec2 first = pixels.front();
    const auto later = std::find_if(pixels.begin(), pixels.end(), [&](glm::uvec2 p) { return p.y == first.y + 1; });
    ASSERT_NE(later, pixels.end());
    std::vector<uint32_t> entryFace(kSize * kSize, volume::kNoFace), entryDepth(kSize * kSize, 0u);
    for (glm::uvec2 p : {*later, first}) entryFace[p.y * kSize + p.x] = b.cellZeroFace;
    volume::AccumulationImage image(kSize, kSize);
    image.at(first.x, first.y) = glm::vec4(0.125f, 0.25f, 0.5f, 0.5f);
    std::vector<uint32_t> exitDepth;
    const std::optional<volume::TraversalFailure> failure = volume::traverseLayer(
        b.setup.frame, b.setup.table, viewOf(b), entryFace, entryDepth, image, exitDepth, 2);
    ASSERT_TRUE(failure.has_value());
    EXPECT_EQ(failure->pixelX, first.x);
    EXPECT_EQ(failure->pixelY, first.y);
    EXPECT_EQ(failure->marker, volume::kExitNotFound);
    EXPECT_EQ(exitDepth[first.y * kSize + first.x], volume::kExitNotFound);
    EXPECT_EQ(exitDepth[later->y * kSize + later->x], volume::kExitNotFound);
    EXPECT_EQ(failure->steps, 0u);
    EXPECT_EQ(failure->cell, b.cellZeroFace);
    EXPECT_EQ(failure->recent[0], b.cellZeroFace & 0xFFFFFFu);
    EXPECT_EQ(failure->recent[1], volume::kNoFace);
    EXPECT_EQ(failure->accumulation, glm::vec4(0.125f, 0.25f, 0.5f, 0.5f));
    const scene::Ray ray = scene::packedCameraRay(b.setup.frame.camera, first.x, first.y);
    EXPECT_EQ(failure->origin, ray.origin);
    EXPECT_EQ(failure->direction, ray.direction);
}

// The check's counters of three bricks with one layer each: the message describes the first
// failing brick and counts the rays of the others (before, they went unmentioned).
TEST(TraversalFailure, TheReportCountsTheFailuresOfTheOtherBricks) {
    std::vector<uint32_t> counters(3 * volume::kTraversalCheckWords, 0);
    counters[1 * volume::kTraversalCheckWords] = 4;  // brick 1: 4 rays found no exit
    counters[1 * volume::kTraversalCheckWords + 2] = 7u | (9u << 16);
    counters[2 * volume::kTraversalCheckWords] = 3;  // brick 2: 3 rays, of them 3 cut
    counters[2 * volume::kTraversalCheckWords + volume::kTraversalLoopCutWord] = 3;
    try {
        volume::reportTraversalFailures(counters, 1);
        FAIL() << "no error";
    } catch (const volume::TraversalError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("brick 1, depth layer 0 failed for 4 rays"), std::string::npos) << message;
        EXPECT_NE(message.find("pixel (7, 9)"), std::string::npos) << message;
        EXPECT_NE(message.find("3 more rays failed in 1 more bricks and layers"), std::string::npos) << message;
    }
}

class TraversalFailureRecord : public testing::GpuTest {};

TEST_F(TraversalFailureRecord, TheGpuRecordReplaysExactlyOnTheHost) {
    const Block b = block(8);
    const std::vector<glm::uvec2> pixels = pixelsMissingCellZero(b, 8);
    ASSERT_FALSE(pixels.empty());
    const scene::Ray ray = scene::packedCameraRay(b.setup.frame.camera, pixels[0].x, pixels[0].y);
    const glm::vec4 accumulation(0.125f, 0.25f, 0.5f, 0.5f);
    const glm::vec2 interval(0.5f, 100.0f);
    const uint32_t entryDepth = std::bit_cast<uint32_t>(1.0f);
    const GpuRayResult gpu = gpuTraverseRay(context(), b.bricked.bricks[0], b.values, b.sampling, b.setup, ray,
                                            b.cellZeroFace, entryDepth, accumulation, interval);
    EXPECT_EQ(gpu.exitDepth, volume::kExitNotFound);
    ASSERT_EQ(gpu.check[0], 1u);
    ASSERT_EQ(gpu.check[3], 1u) << "the failed ray offers its record";
    const volume::TraversalFailure recorded = volume::traversalFailureFromWords(
        std::span(gpu.check).subspan(volume::kTraversalRecordWord, volume::kTraversalFailureWords));
    EXPECT_EQ(recorded.origin, ray.origin);
    EXPECT_EQ(recorded.direction, ray.direction);

    // The reference, given nothing but the record, fails in the same state, bit for bit.
    volume::LayerRayResult replay =
        volume::traverseRay(singleRayFrame(b.setup.frame, ray), b.setup.table, viewOf(b),
                            {recorded.origin, recorded.direction}, recorded.entryFace, recorded.entryDepth,
                            recorded.accumulation, recorded.interval);
    ASSERT_EQ(replay.exitDepth, recorded.marker);
    EXPECT_EQ(volume::toWords(replay.failure), volume::toWords(recorded))
        << volume::describe(recorded) << "\nreplayed: " << volume::describe(replay.failure);
    EXPECT_EQ(recorded.accumulation, accumulation);
    EXPECT_EQ(recorded.interval, interval);
    // The renderer's error message carries the record.
    try {
        volume::reportTraversalFailures(gpu.check, 1);
        FAIL() << "the failure was not reported";
    } catch (const volume::TraversalError& e) {
        EXPECT_NE(std::string(e.what()).find(volume::describe(recorded)), std::string::npos) << e.what();
    }
}

// A ray up a column of 8 hexahedra whose sixth cell has only its bottom face left (the others
// collapsed to one vertex): the ray finds no exit face there, at step 5. A loop budget of 8 runs
// suspends it after every cell, so it fails in the sixth dispatch, five resumes on; the record
// it leaves (steps, cell, recent faces, accumulation) must be the state the reference fails in,
// bit for bit, as for a ray that never waited.
TEST_F(TraversalFailureRecord, AFailureAfterResumedDispatchesReplaysExactly) {
    const mesh::Mesh column = tsfsl_test::hexBlock(1, 1, 8);
    mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(column, 64);
    ASSERT_EQ(bricked.bricks.size(), 1u);
    mesh::bricks::Brick& brick = bricked.bricks[0];
    const auto local = [&](uint32_t cell) {
        return uint32_t(std::find(brick.globalCells.begin(), brick.globalCells.end(), cell) - brick.globalCells.begin());
    };
    std::vector<uint32_t>& words = brick.tsfsl.words;
    for (const mesh::tsfsl::FaceRef face : mesh::tsfsl::facesOfCell(words, {brick.tsfsl.cellAddress[local(5)], true})) {
        const std::optional<mesh::tsfsl::FaceRef> across = mesh::tsfsl::stepAcross(words, face);
        if (across && mesh::tsfsl::cellIndexOf(words, *across) == local(4)) continue;
        const uint32_t size = mesh::tsfsl::sizeOf(words[face.address]);
        ASSERT_EQ(size, 4u);
        std::fill_n(words.begin() + face.address + 2, 3, words[face.address + 1]);
    }

    volume::BrickValues values;
    for (uint32_t v = 0; v < brick.tsfsl.pointCount; ++v) values.push_back(volume::VertexValue(0.1f * float(v % 7), 1.0f));
    const volume::UnstructuredSampling sampling{SamplingMode::Linear, 0.0f};
    const FrameSetup setup = makeFrame(scene::Camera{}, rampTransfer(0.1f, 1.0f), 0.25f,
                                       volume::MarchMode::EmissionAbsorption, 1);
    const scene::Ray ray{{0.5f, 0.5f, -1.0f}, {0.0f, 0.0f, 1.0f}};
    const Entry entry = bruteForceEntry(brick, ray);
    ASSERT_NE(entry.face, volume::kNoFace);
    const glm::vec4 accumulation(0.0625f, 0.125f, 0.25f, 0.125f);
    const volume::UnstructuredBrickView view = volume::brickView(brick, values, sampling);
    const volume::LayerRayResult reference = volume::traverseRay(singleRayFrame(setup.frame, ray), setup.table, view,
                                                                 ray, entry.face, entry.depth, accumulation,
                                                                 volume::kWholeRay);
    ASSERT_EQ(reference.exitDepth, volume::kExitNotFound);
    ASSERT_EQ(reference.failure.steps, 5u);

    constexpr uint32_t kLoopRuns = 8;  // fewer than a hexahedron's faces and triangles take
    // Four dispatches leave the ray waiting in the fifth cell: nothing has failed yet.
    const GpuRayResult waiting = gpuTraverseRay(context(), brick, values, sampling, setup, ray, entry.face, entry.depth,
                                                accumulation, volume::kWholeRay, kLoopRuns, 4);
    EXPECT_EQ(waiting.exitDepth, volume::kNoFurtherLayer);
    EXPECT_EQ(waiting.check[0], 0u);
    const GpuRayResult gpu = gpuTraverseRay(context(), brick, values, sampling, setup, ray, entry.face, entry.depth,
                                            accumulation, volume::kWholeRay, kLoopRuns, 16);
    EXPECT_EQ(gpu.exitDepth, volume::kExitNotFound);
    ASSERT_EQ(gpu.check[0], 1u);
    ASSERT_EQ(gpu.check[3], 1u) << "the failed ray offers its record";
    const volume::TraversalFailure recorded = volume::traversalFailureFromWords(
        std::span(gpu.check).subspan(volume::kTraversalRecordWord, volume::kTraversalFailureWords));
    EXPECT_EQ(volume::toWords(recorded), volume::toWords(reference.failure))
        << volume::describe(recorded) << "\nreference: " << volume::describe(reference.failure);
}

// One cell crossed in 100,000 sub-steps: more loop iterations than llvmpipe lets one shader
// invocation run (65535 over all its loops). The shader must not return the shortened sum as
// if it were the segment's: it marks the ray as cut, which the check counts and names.
TEST_F(TraversalFailureRecord, LoopsTheDriverCutsShortAreReportedNotDrawn) {
    const mesh::Mesh cube = tsfsl_test::hexBlock(1, 1, 1);
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(cube, 64);
    const mesh::bricks::Brick& brick = bricked.bricks[0];
    const volume::BrickValues values(brick.globalCells.size(), volume::VertexValue(0.5f, 1.0f));
    const volume::UnstructuredSampling sampling{SamplingMode::Constant, 0.0f};
    const FrameSetup setup = makeFrame(scene::Camera{}, rampTransfer(0.5f, 1.0f), 1e-5f,
                                       volume::MarchMode::EmissionAbsorption, 1);
    const scene::Ray ray{{0.5f, 0.5f, -1.0f}, {0.0f, 0.0f, 1.0f}};
    const Entry entry = bruteForceEntry(brick, ray);
    ASSERT_NE(entry.face, volume::kNoFace);
    const volume::UnstructuredBrickView view = volume::brickView(brick, values, sampling);
    const volume::LayerRayResult reference =
        volume::traverseRay(singleRayFrame(setup.frame, ray), setup.table, view, ray, entry.face, entry.depth,
                            glm::vec4(0.0f), volume::kWholeRay);
    ASSERT_FALSE(volume::isTraversalFailure(reference.exitDepth));
    ASSERT_GT(reference.accumulation.a, 0.0f);
    const GpuRayResult gpu = gpuTraverseRay(context(), brick, values, sampling, setup, ray, entry.face, entry.depth,
                                            glm::vec4(0.0f), volume::kWholeRay);
    if (context().deviceName().find("llvmpipe") != std::string::npos) {
        EXPECT_EQ(gpu.exitDepth, volume::kLoopCut);
        EXPECT_EQ(gpu.check[0], 1u);
        EXPECT_EQ(gpu.check[volume::kTraversalLoopCutWord], 1u);
        try {
            volume::reportTraversalFailures(gpu.check, 1);
            FAIL() << "the cut was not reported";
        } catch (const volume::TraversalError& e) {
            EXPECT_NE(std::string(e.what()).find("1 were cut short by the GPU driver"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("the shader's loops cut short by the driver"), std::string::npos) << e.what();
        }
    } else {  // a driver without the limit runs every sub-step
        EXPECT_EQ(gpu.exitDepth, reference.exitDepth);
        EXPECT_NEAR(gpu.accumulation.a, reference.accumulation.a, 1e-3f);
    }
}

}  // namespace
}  // namespace facetray::unstructured_test
