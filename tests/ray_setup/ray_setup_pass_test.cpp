// The GPU ray setup passes (engine/volume/ray_setup_pass.h) against the C++ reference.
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "ray_setup/ray_setup_support.h"
#include "support/gpu_test.h"
#include "tsfsl/test_meshes.h"
#include "volume/device_vertices.h"
#include "volume/ray_setup_pass.h"
#include "volume/ray_setup_reference.h"

namespace facetray::ray_setup_test {
namespace {

using mesh::Mesh;
using mesh::bricks::Brick;
using scene::Projection;
using volume::kNoFaceReference;
using volume::RaySetupLayer;

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr uint32_t N = kImageSize;

struct DeviceBrick {
    gpu::Buffer words, vertices, boundaryFaces;
    uint32_t boundaryFaceCount, maxFaceTriangles;
    std::optional<volume::SetupBox> walkTo;  // none: every ray starts at its nearest entry
    DeviceBrick(gpu::Context& context, const Brick& brick)
        : words(context, brick.tsfsl.words.size() * sizeof(uint32_t)),
          vertices(gpu::deviceArray(context, volume::deviceVertices(brick.tsfsl.vertices, {}))),
          boundaryFaces(context, std::max<size_t>(brick.boundaryFaces.size(), 1) * sizeof(uint32_t)),
          boundaryFaceCount(uint32_t(brick.boundaryFaces.size())),
          maxFaceTriangles(volume::largestFaceTriangleCount(brick.tsfsl.words, brick.boundaryFaces)) {
        words.upload<uint32_t>(brick.tsfsl.words);
        if (boundaryFaceCount) boundaryFaces.upload<uint32_t>(brick.boundaryFaces);
    }
    volume::RaySetupBrick view() const {
        return {words, vertices, boundaryFaces, boundaryFaceCount, maxFaceTriangles, walkTo};
    }
};

class RaySetupPass : public testing::GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        pipelines_ = std::make_unique<volume::RaySetupPipelines>(context());
    }
    void TearDown() override {
        pipelines_.reset();
        GpuTest::TearDown();
    }

    // One layer on the GPU; tMin empty for layer 0, else uploaded as the previous exit_depth.
    RaySetupLayer run(const DeviceBrick& brick, const scene::PackedCamera& camera, std::span<const float> tMin,
                      std::optional<volume::PixelRect> rect = std::nullopt) {
        graph::FrameGraph graph;
        graph::ResourceHandle previous;
        gpu::Image exitDepth;
        if (!tMin.empty()) {
            std::vector<uint32_t> bits(tMin.size());
            for (size_t i = 0; i < bits.size(); ++i)
                bits[i] = tMin[i] < kInfinity ? std::bit_cast<uint32_t>(tMin[i]) : 0xFFFFFFFFu;
            exitDepth = gpu::Image(context(), N, N, VK_FORMAT_R32_UINT);
            exitDepth.upload(std::as_bytes(std::span(bits)));
            previous = graph.importImage("exit_depth", exitDepth);
        }
        const volume::RaySetupImages images =
            volume::addRaySetup(graph, *pipelines_, brick.view(), {camera, N, N, rect}, previous);
        graph.markOutput(images.entryFace);
        graph.markOutput(images.entryDepth);
        graph::ResourcePool pool(context());
        graph::ExecuteOptions options;
        options.dumpImages = true;
        const graph::ExecuteResult result = graph.execute(context(), pool, options);
        passNames_.clear();
        for (const graph::PassTiming& p : result.passes) passNames_.push_back(p.name);

        RaySetupLayer layer{N, N, std::vector<uint32_t>(N * N), std::vector<float>(N * N)};
        std::vector<uint32_t> depthBits(N * N);
        for (const graph::DumpedImage& d : result.dumps) {
            if (d.resource == "entry_face") std::memcpy(layer.entryFace.data(), d.texels.data(), d.texels.size());
            if (d.resource == "entry_depth") std::memcpy(depthBits.data(), d.texels.data(), d.texels.size());
        }
        for (size_t i = 0; i < depthBits.size(); ++i)
            layer.entryT[i] = depthBits[i] == 0xFFFFFFFFu ? kInfinity : std::bit_cast<float>(depthBits[i]);
        return layer;
    }

    // Faces equal per pixel except where the GPU's face is entered within 1e-6 (relative) of
    // the reference's t (a tie the two rays' rounding may resolve either way); returns how
    // many such pixels there were. Depths within 1e-5 relative.
    size_t expectMatchesReference(const Brick& brick, const DeviceBrick& device, const scene::PackedCamera& camera,
                                  std::span<const float> tMin) {
        const std::vector<float> zeros(N * N, 0.0f);
        const RaySetupLayer expected =
            volume::referenceRaySetup(brick, camera, N, N, tMin.empty() ? zeros : tMin, device.walkTo);
        const RaySetupLayer actual = run(device, camera, tMin);
        size_t ties = 0, failures = 0;
        for (uint32_t y = 0; y < N; ++y)
            for (uint32_t x = 0; x < N; ++x) {
                const size_t i = size_t(y) * N + x;
                const float tRef = expected.entryT[i], tGpu = actual.entryT[i];
                const bool depthOk = tRef == kInfinity ? tGpu == kInfinity : std::abs(tGpu - tRef) <= 1e-5f * tRef;
                bool faceOk = actual.entryFace[i] == expected.entryFace[i];
                if (!faceOk && actual.entryFace[i] != kNoFaceReference && expected.entryFace[i] != kNoFaceReference) {
                    const float tOther = faceEntryT(brick, camera, x, y, actual.entryFace[i], tMin.empty() ? 0.0f : tMin[i]);
                    faceOk = std::abs(tOther - tRef) <= 1e-6f * tRef;
                    ties += faceOk;
                }
                if ((!depthOk || !faceOk) && ++failures <= 5)
                    ADD_FAILURE() << "pixel " << x << "," << y << ": gpu face " << actual.entryFace[i] << " t " << tGpu
                                  << ", reference face " << expected.entryFace[i] << " t " << tRef;
            }
        EXPECT_EQ(failures, 0u);
        return ties;
    }

    std::unique_ptr<volume::RaySetupPipelines> pipelines_;
    std::vector<std::string> passNames_;
};

TEST_F(RaySetupPass, SmallMeshesMatchTheReferenceInEveryLayer) {
    const Mesh meshes[] = {
        tsfsl_test::meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}}),
        tsfsl_test::hexBlock(3, 2, 2, 0.2),
        lShapedBlock(),  // entered twice
    };
    for (const Mesh& m : meshes) {
        const Brick brick = wholeMeshBrick(m);
        const DeviceBrick device(context(), brick);
        for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
            const scene::PackedCamera camera = viewOf(mesh::meshBounds(m), {1.0f, -1.0f, -0.3f}, p).packed(N, N);
            EXPECT_EQ(expectMatchesReference(brick, device, camera, {}), 0u);
            // The next layer from where the rays left the submesh.
            const RaySetupLayer first = volume::referenceRaySetup(brick, camera, N, N, std::vector<float>(N * N, 0.0f));
            const std::vector<float> exits = submeshExit(brick, camera, first);
            EXPECT_EQ(expectMatchesReference(brick, device, camera, exits), 0u);
        }
    }
    EXPECT_EQ(passNames_, (std::vector<std::string>{"ray_setup_clear", "ray_setup_depth", "ray_setup_face"}));
}

TEST_F(RaySetupPass, TheLIsEnteredASecondTimeBehindItsNotch) {
    const Mesh l = lShapedBlock();
    const Brick brick = wholeMeshBrick(l);
    const DeviceBrick device(context(), brick);
    const scene::PackedCamera camera = viewOf(mesh::meshBounds(l), {1, -1, 0}, Projection::Orthographic).packed(N, N);
    const RaySetupLayer first = run(device, camera, {});
    std::vector<float> exits = submeshExit(brick, camera, first);
    const RaySetupLayer second = run(device, camera, exits);
    size_t reentries = 0;
    for (size_t i = 0; i < second.entryT.size(); ++i)
        if (second.entryFace[i] != kNoFaceReference) {
            ++reentries;
            EXPECT_GT(second.entryT[i], exits[i]);
        }
    EXPECT_GT(reentries, 100u);
    EXPECT_EQ(expectMatchesReference(brick, device, camera, exits), 0u);
}

TEST_F(RaySetupPass, AnEyeInsideTheMeshMatchesTheReference) {
    const Mesh l = lShapedBlock();
    const Brick brick = wholeMeshBrick(l);
    const DeviceBrick device(context(), brick);
    const scene::PackedCamera packed = eyeInsideTheL().packed(N, N);
    EXPECT_EQ(expectMatchesReference(brick, device, packed, {}), 0u);
    size_t entries = 0;
    for (uint32_t f : run(device, packed, {}).entryFace) entries += f != kNoFaceReference;
    EXPECT_GT(entries, 100u);  // the slab z in [0, 1] is a band across the wide view
}

TEST_F(RaySetupPass, NonFiniteExitDepthsEndThePixel) {
    const Mesh l = lShapedBlock();
    const Brick brick = wholeMeshBrick(l);
    const DeviceBrick device(context(), brick);
    const scene::PackedCamera camera = viewOf(mesh::meshBounds(l), {1, -1, 0}, Projection::Orthographic).packed(N, N);
    // The traversal's failure markers (0xFFFFFFFE, 0xFFFFFFFD) and any NaN: no further layer.
    std::vector<float> tMin(N * N, 0.0f);
    const uint32_t markers[] = {0xFFFFFFFEu, 0xFFFFFFFDu, 0x7FC00000u};
    for (size_t i = 0; i < tMin.size(); i += 2) tMin[i] = std::bit_cast<float>(markers[(i / 2) % 3]);
    const RaySetupLayer layer = run(device, camera, tMin);
    size_t entries = 0;
    for (size_t i = 0; i < tMin.size(); ++i) {
        if (i % 2 == 0) {
            EXPECT_EQ(layer.entryFace[i], kNoFaceReference);
        }
        entries += layer.entryFace[i] != kNoFaceReference;
    }
    EXPECT_GT(entries, 200u);  // the other half of the L's pixels
    EXPECT_EQ(expectMatchesReference(brick, device, camera, tMin), 0u);
}

TEST_F(RaySetupPass, RaysAlongSharedEdgesNeverFallThrough) {
    const Mesh block = tsfsl_test::hexBlock(4, 4, 4);
    const Brick brick = wholeMeshBrick(block);
    const DeviceBrick device(context(), brick);
    const scene::PackedCamera camera = gridAlignedHeadOn().packed(N, N);
    const RaySetupLayer layer = run(device, camera, {});
    size_t entries = 0;
    for (uint32_t y = 0; y < N; ++y)
        for (uint32_t x = 0; x < N; ++x) {
            const bool inside = x >= 16 && x <= 48 && y >= 16 && y <= 48;
            const bool entry = layer.entryFace[y * N + x] != kNoFaceReference;
            EXPECT_EQ(entry, inside) << x << "," << y;
            entries += entry;
            if (entry) {
                EXPECT_EQ(layer.entryT[y * N + x], 6.0f);
            }
        }
    EXPECT_EQ(entries, 33u * 33u);
    // Every ray here runs along an edge or through a vertex, so neighbouring faces tie at
    // bit-identical t (the rays and depths are exact in binary): the smallest face reference
    // must win on both sides, no disagreement allowed.
    EXPECT_EQ(expectMatchesReference(brick, device, camera, {}), 0u);
}

TEST_F(RaySetupPass, ABrickLimitedToItsScreenRectangleKeepsItsEntriesThere) {
    const Mesh m = loadTestMesh("gen:hexbox?nx=8&ny=8&nz=8");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(m, 128);
    const Brick& brick = bricked.bricks[1];
    const DeviceBrick device(context(), brick);
    const scene::PackedCamera camera =
        viewOf(mesh::meshBounds(m), {-0.5f, -1.0f, -0.7f}, Projection::Perspective).packed(N, N);
    const volume::PixelRect rect = volume::projectedBoxRect(camera, N, N, brick.box);
    const RaySetupLayer limited = run(device, camera, {}, rect);
    const RaySetupLayer expected = volume::referenceRaySetup(brick, camera, N, N, std::vector<float>(N * N, 0.0f));
    size_t inside = 0, outside = 0;
    for (int32_t y = 0; y < int32_t(N); ++y)
        for (int32_t x = 0; x < int32_t(N); ++x) {
            const size_t i = size_t(y) * N + x;
            if (x >= rect.x0 && x <= rect.x1 && y >= rect.y0 && y <= rect.y1) {
                inside += limited.entryFace[i] != kNoFaceReference;
                EXPECT_EQ(limited.entryFace[i], expected.entryFace[i]);
            } else {
                outside += expected.entryFace[i] != kNoFaceReference;
                EXPECT_EQ(limited.entryFace[i], kNoFaceReference);
            }
        }
    EXPECT_GT(inside, 100u);
    EXPECT_GT(outside, 0u) << "the unclipped submesh reaches beyond the box on screen";
}

struct MeshCase {
    const char* name;
    const char* source;
    uint32_t maxCellsPerBrick;
};

class RaySetupPassMeshes : public RaySetupPass, public ::testing::WithParamInterface<MeshCase> {};

// Each brick with rays starting at their nearest entry, and walked to its box (the fringe of
// cells beyond it crossed before the box starts none).
TEST_P(RaySetupPassMeshes, EveryBrickMatchesTheReferenceInBothProjections) {
    const MeshCase& c = GetParam();
    const Mesh m = loadTestMesh(c.source);
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(m, c.maxCellsPerBrick);
    size_t ties = 0, walkedElsewhere = 0;
    for (size_t b = 0; b < bricked.bricks.size(); ++b) {
        const Brick& brick = bricked.bricks[b];
        DeviceBrick device(context(), brick);
        for (const bool walked : {false, true}) {
            device.walkTo.reset();
            if (walked) device.walkTo = volume::SetupBox{glm::vec3(brick.box.lo), glm::vec3(brick.box.hi)};
            const std::string brickName = "brick " + std::to_string(b) + (walked ? " walked to its box" : "");
            for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
                SCOPED_TRACE(brickName + (p == Projection::Perspective ? " perspective" : " orthographic"));
                const scene::PackedCamera camera = viewOf(mesh::meshBounds(m), {-0.6f, -1.0f, -0.45f}, p).packed(N, N);
                ties += expectMatchesReference(brick, device, camera, {});
                const RaySetupLayer first =
                    volume::referenceRaySetup(brick, camera, N, N, std::vector<float>(N * N, 0.0f), device.walkTo);
                if (walked) {
                    const RaySetupLayer nearest =
                        volume::referenceRaySetup(brick, camera, N, N, std::vector<float>(N * N, 0.0f));
                    for (size_t i = 0; i < first.entryFace.size(); ++i)
                        walkedElsewhere += first.entryFace[i] != nearest.entryFace[i];
                }
                ties += expectMatchesReference(brick, device, camera, submeshExit(brick, camera, first));
            }
            SCOPED_TRACE(brickName + " from inside");
            ties += expectMatchesReference(brick, device, eyeInside(m).packed(N, N), {});
        }
    }
    EXPECT_EQ(ties, 0u);
    if (bricked.bricks.size() > 1) {
        EXPECT_GT(walkedElsewhere, 0u) << "some rays must start elsewhere when walked";
    }
}

INSTANTIATE_TEST_SUITE_P(Meshes, RaySetupPassMeshes,
                         ::testing::Values(MeshCase{"hexbox", "gen:hexbox?nx=10&ny=8&nz=6", 120},
                                           MeshCase{"poly", "gen:poly?cells=400", 100},
                                           MeshCase{"hotRoomDual", "hotRoomDual", 3000}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace facetray::ray_setup_test
