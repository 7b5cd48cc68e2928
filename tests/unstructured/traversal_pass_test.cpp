// The GPU traversal pass (with the GPU ray setup) against the C++ reference renderer, every
// sampling mode, both projections, on a generated polyhedral mesh and on hotRoomDual.
#include <algorithm>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "graph/frame_graph.h"
#include "io/image_file.h"
#include "mesh/generators/generate.h"
#include "mesh/point_interpolation.h"
#include "mesh/tsfsl/traversal.h"
#include "ray_setup/ray_setup_support.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "tsfsl/test_meshes.h"
#include "unstructured/unstructured_support.h"
#include "volume/ray_setup_pass.h"
#include "volume/surface_pass.h"
#include "volume/traversal_check_pass.h"
#include "volume/structured_march_pass.h"
#include "volume/unstructured_reference.h"
#include "volume/unstructured_traversal_pass.h"

namespace facetray::unstructured_test {
namespace {

using volume::SamplingMode;
constexpr uint32_t kSize = 48;
constexpr uint32_t kMaxLayers = 3;

struct Scene {
    const mesh::bricks::BrickedMesh* bricked;
    const std::vector<volume::BrickValues>* cellValues;
    const std::vector<volume::BrickValues>* pointValues;
    mesh::Bounds box;
    float sMin, sMax;
    float unitDistanceFraction;  // of the box diagonal
};

// A mesh in bricks with hashed cell values and the point field 0.5 + 0.5 sin(5x - 2y)
// (wavyMesh, below), which its Scene points into.
struct WavyMesh {
    mesh::bricks::BrickedMesh bricked;
    std::vector<volume::BrickValues> cellValues, pointValues;
    mesh::Bounds box;
    Scene scene() const { return {&bricked, &cellValues, &pointValues, box, 0.0f, 1.0f, 0.125f}; }
};

class TraversalPass : public testing::GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        setup_ = std::make_unique<volume::RaySetupPipelines>(context());
        traverse_ = std::make_unique<volume::UnstructuredPipelines>(context());
        volumePipelines_ = std::make_unique<volume::VolumePipelines>(context());
    }
    void TearDown() override {
        setup_.reset();
        traverse_.reset();
        volumePipelines_.reset();
        GpuTest::TearDown();
    }

    static scene::TransferFunction transfer(const Scene& s) {
        scene::TransferFunction t;
        t.colors = {{0.0f, {0.1f, 0.2f, 0.9f}}, {0.5f, {0.9f, 0.9f, 0.8f}}, {1.0f, {0.9f, 0.1f, 0.1f}}};
        t.opacity = {{0.0f, 0.05f}, {0.6f, 0.4f}, {1.0f, 0.9f}};
        t.s_min = s.sMin;
        t.s_max = s.sMax;
        t.unit_distance = float(glm::length(s.box.extent())) * s.unitDistanceFraction;
        return t;
    }

    // The loop budget per ray and dispatch (0: the device's) and the dispatches per brick and
    // layer to begin with; more where rays were left waiting, as the renderer does.
    struct Budget {
        uint32_t loopRunsPerRay;
        uint32_t dispatches;
    };
    static constexpr Budget kDeviceBudget{0, 1};
    // What the frames took: how often the frame was rendered, and of the last one the resume
    // records (per slot and dispatch {groups, 1, 1, rays left waiting}) and dispatches per slot.
    struct Resumes {
        uint32_t frames = 0;
        std::vector<uint32_t> records;
        uint32_t recordsPerSlot = 0;
        std::vector<uint32_t> dispatches;
    };

    // Renders on the GPU: per brick front to back, kMaxLayers layers of ray setup + traversal.
    io::RgbaImage gpuImage(const Scene& s, const FrameSetup& setup, const std::vector<volume::UnstructuredSampling>& sampling,
                           const Budget& budget = kDeviceBudget, Resumes* resumes = nullptr) {
        volume::UnstructuredVolume device(context(), *s.bricked, valuesFor(s, sampling), sampling);
        volume::VolumeFrameResources frame(context());
        frame.update(setup.frame, setup.table);
        gpu::Image color(context(), kSize, kSize, VK_FORMAT_R32G32B32A32_SFLOAT);
        const uint32_t slots = uint32_t(s.bricked->bricks.size()) * kMaxLayers;
        gpu::Buffer failureBuffer(context(), slots * volume::kTraversalCheckWords * sizeof(uint32_t));
        const volume::TraversalResumeBuffer resumeBuffer(
            context(), kSize, kSize, slots, budget.loopRunsPerRay ? budget.loopRunsPerRay : volume::deviceRayBudget(context()));
        volume::TraversalDispatches dispatches(slots, budget.dispatches);
        graph::ExecuteResult result;
        uint32_t frames = 0;
        do {
            graph::FrameGraph graph;
            graph::ResourceHandle accumulation = volume::addClearAccumulation(
                graph, graph.createImage("accumulation", {kSize, kSize, VK_FORMAT_R32G32B32A32_SFLOAT}));
            const graph::ResourceHandle interval = volume::addClearRayInterval(graph, kSize, kSize);
            graph::ResourceHandle failures =
                volume::addClearTraversalFailures(graph, graph.importBuffer("traversal_failures", failureBuffer));
            graph::ResourceHandle resume = volume::addClearTraversalResume(
                graph, graph.importBuffer("traversal_resume", resumeBuffer.buffer()), resumeBuffer);
            for (uint32_t b : volume::brickOrder(s.bricked->tree, setup.frame.camera)) {
                graph::ResourceHandle previousExit;
                for (uint32_t layer = 0; layer < kMaxLayers; ++layer) {
                    const uint32_t slot = b * kMaxLayers + layer;
                    const volume::RaySetupImages entry = volume::addRaySetup(
                        graph, *setup_, device.raySetupBrick(b), {setup.frame.camera, kSize, kSize, std::nullopt}, previousExit);
                    const volume::TraversalImages out = volume::addUnstructuredTraversal(
                        graph, *traverse_, frame, device, b, entry.entryFace, entry.entryDepth, accumulation, interval,
                        {failures, slot}, {resume, &resumeBuffer, dispatches[slot]}, kSize, kSize,
                        volume::wholeImage(kSize, kSize));
                    accumulation = out.accumulation;
                    previousExit = out.exitDepth;
                    failures = out.failures;
                    resume = out.resume;
                    graph.markOutput(out.exitDepth);
                }
            }
            graph.markOutput(failures);
            graph.markOutput(resume);
            const graph::ResourceHandle output = volume::addFinishComposite(
                graph, *volumePipelines_, frame, accumulation, graph.importImage("color", color), kSize, kSize);
            graph.markOutput(output);
            graph::ResourcePool pool(context());
            graph::ExecuteOptions options;
            options.dumpImages = true;
            result = graph.execute(context(), pool, options);
            ++frames;
        } while (dispatches.growWhereRaysWaited(resumeBuffer.records(), resumeBuffer.layout(), kMaxLayers));
        // Per brick and layer the exit depths its last dispatch left (resumes follow the traversal).
        std::vector<const graph::DumpedImage*> exitImages;
        for (const graph::DumpedImage& d : result.dumps) {
            if (d.resource != "exit_depth") continue;
            if (d.pass == "tsfsl_traverse") exitImages.push_back(&d);
            else if (!exitImages.empty()) exitImages.back() = &d;
        }
        EXPECT_EQ(exitImages.size(), slots);
        for (size_t i = 0; i < exitImages.size(); ++i) {
            std::vector<uint32_t> exit(kSize * kSize);
            std::memcpy(exit.data(), exitImages[i]->texels.data(), exit.size() * sizeof(uint32_t));
            EXPECT_NO_THROW(volume::checkExitDepths(exit, kSize, uint32_t(i / kMaxLayers), uint32_t(i % kMaxLayers)));
        }
        const std::vector<uint32_t> records = failureBuffer.download<uint32_t>();
        for (size_t slot = 0; slot < records.size(); slot += volume::kTraversalCheckWords)
            EXPECT_EQ(records[slot + 3], 0u) << "slot " << slot / volume::kTraversalCheckWords << " recorded a failed ray";
        if (resumes) {
            *resumes = {frames, resumeBuffer.records(), resumeBuffer.layout().recordsPerSlot, {}};
            for (uint32_t slot = 0; slot < slots; ++slot) resumes->dispatches.push_back(dispatches[slot]);
        }
        const std::vector<std::byte> texels = color.download();
        io::RgbaImage image{kSize, kSize, std::vector<float>(kSize * kSize * 4)};
        std::memcpy(image.pixels.data(), texels.data(), image.pixels.size() * sizeof(float));
        return image;
    }

    // Per brick: cell values for the constant mode, point values otherwise.
    static std::vector<volume::BrickValues> valuesFor(const Scene& s, const std::vector<volume::UnstructuredSampling>& sampling) {
        std::vector<volume::BrickValues> values;
        for (size_t b = 0; b < sampling.size(); ++b)
            values.push_back(sampling[b].mode == SamplingMode::Constant ? (*s.cellValues)[b] : (*s.pointValues)[b]);
        return values;
    }

    static io::RgbaImage referenceImage(const Scene& s, const FrameSetup& setup,
                                        const std::vector<volume::UnstructuredSampling>& sampling) {
        const volume::UnstructuredReferenceResult r = volume::renderUnstructuredReference(
            *s.bricked, valuesFor(s, sampling), setup.frame, setup.table, sampling, kMaxLayers, 2);
        io::RgbaImage image{kSize, kSize, {}};
        for (const glm::vec4& p : r.image) image.pixels.insert(image.pixels.end(), {p.r, p.g, p.b, p.a});
        return image;
    }

    void expectMatches(const std::string& label, const Scene& s, const FrameSetup& setup,
                       const std::vector<volume::UnstructuredSampling>& sampling,
                       const Budget& budget = kDeviceBudget, Resumes* resumes = nullptr) {
        const io::RgbaImage reference = referenceImage(s, setup, sampling);
        size_t covered = 0;
        for (size_t i = 3; i < reference.pixels.size(); i += 4) covered += reference.pixels[i] > 0.01f;
        ASSERT_GT(covered, kSize * kSize / 5) << label << ": the reference image is almost empty";
        const io::RgbaImage actual = gpuImage(s, setup, sampling, budget, resumes);
        const testing::ImageDifference d = testing::compareImages(actual, reference, kMaxError);
        std::cout << label << ": max " << d.maxError << ", mean " << d.meanError << "\n";
        testing::expectImagesMatch(label, actual, reference, kMaxError, kMeanError);
    }

    void expectMatchesReference(const std::string& name, const Scene& s) {
        const glm::vec3 views[] = {{0.3f, -1.0f, -0.45f}, {-0.7f, 0.25f, 0.6f}};
        const volume::UnstructuredSampling modes[] = {{SamplingMode::Linear, 0.0f},
                                                      {SamplingMode::Constant, 0.0f},
                                                      {SamplingMode::MeanValue, 0.0f},
                                                      {SamplingMode::Adaptive, float(glm::length(s.box.extent())) / 40.0f}};
        for (int projection = 0; projection < 2; ++projection)
            for (int variant = 0; variant < 5; ++variant) {
                // Four sampling modes with emission-absorption, then linear with maximum intensity.
                const volume::UnstructuredSampling& sampling = modes[variant % 4];
                const auto compositing =
                    variant < 4 ? volume::MarchMode::EmissionAbsorption : volume::MarchMode::MaximumIntensity;
                const scene::Camera camera = ray_setup_test::viewOf(
                    s.box, views[projection], projection ? scene::Projection::Perspective : scene::Projection::Orthographic);
                const FrameSetup setup = makeFrame(camera, transfer(s), float(glm::length(s.box.extent())) / 150.0f,
                                                   compositing, kSize, 1.0f / 255.0f);
                const std::string label = name + (projection ? "_perspective_" : "_orthographic_") +
                                          std::to_string(int(sampling.mode)) + (variant < 4 ? "" : "_mip");
                expectMatches(label, s, setup, std::vector(s.bricked->bricks.size(), sampling));
            }
    }

    // A wavy mesh seen in perspective, emission-absorption.
    static FrameSetup wavyFrame(const Scene& s) {
        const scene::Camera camera = ray_setup_test::viewOf(s.box, {0.4f, -0.8f, 0.45f}, scene::Projection::Perspective);
        return makeFrame(camera, transfer(s), float(glm::length(s.box.extent())) / 150.0f,
                         volume::MarchMode::EmissionAbsorption, kSize, 1.0f / 255.0f);
    }

    // The frame rendered with a loop budget below what one cell takes (defined below).
    void expectResumedRaysMatchTheReference(const std::string& name, const mesh::Mesh& m, uint32_t cellsPerBrick);

    // Measured on lavapipe: constant, linear and maximum intensity agree to ~1e-5, mean value
    // to 5e-5 (hotRoomDual); means stay below 3e-6.
    static constexpr double kMaxError = 1e-4;
    static constexpr double kMeanError = 1e-5;

private:
    std::unique_ptr<volume::RaySetupPipelines> setup_;
    std::unique_ptr<volume::UnstructuredPipelines> traverse_;
    std::unique_ptr<volume::VolumePipelines> volumePipelines_;
};

std::vector<float> hashedCellField(uint32_t cells) {
    std::vector<float> field(cells);
    for (uint32_t c = 0; c < cells; ++c) field[c] = float((c * 2654435761u) >> 8) / float(1u << 24);
    return field;
}

WavyMesh wavyMesh(const mesh::Mesh& m, uint32_t cellsPerBrick) {
    WavyMesh w{mesh::bricks::buildBricks(m, cellsPerBrick), {}, {}, mesh::meshBounds(m)};
    std::vector<float> points;
    for (const glm::dvec3& p : m.points) points.push_back(float(0.5 + 0.5 * std::sin(5.0 * p.x - 2.0 * p.y)));
    w.cellValues = volume::gatherBrickValues(w.bricked, hashedCellField(m.cellCount), mesh::FieldLocation::Cell);
    w.pointValues = volume::gatherBrickValues(w.bricked, points, mesh::FieldLocation::Point);
    return w;
}

TEST_F(TraversalPass, GeneratedPolyhedraMatchTheReference) {
    const mesh::Mesh poly = mesh::generateMesh("gen:poly?cells=1200");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(poly, 500);
    std::vector<float> points;
    for (const glm::dvec3& p : poly.points) points.push_back(float(0.5 + 0.5 * std::sin(6.0 * p.x) * std::cos(4.0 * p.y + 2.0 * p.z)));
    const auto cellValues = volume::gatherBrickValues(bricked, hashedCellField(poly.cellCount), mesh::FieldLocation::Cell);
    const auto pointValues = volume::gatherBrickValues(bricked, points, mesh::FieldLocation::Point);
    expectMatchesReference("traverse_poly", {&bricked, &cellValues, &pointValues, mesh::meshBounds(poly), 0.0f, 1.0f, 0.125f});
}

// Bricks of tetrahedra only take the traversal's tetrahedron variant (each vertex fetched once).
TEST_F(TraversalPass, TetrahedraMatchTheReference) {
    const mesh::Mesh tets = tsfsl_test::tetBlock(9, 8, 7, 0.25, 3);
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(tets, 800);
    ASSERT_GT(bricked.bricks.size(), 2u);
    for (const mesh::bricks::Brick& brick : bricked.bricks)
        ASSERT_TRUE(mesh::tsfsl::everyCellIsTetrahedron(brick.tsfsl.words, brick.tsfsl.cellAddress));
    std::vector<float> points;
    for (const glm::dvec3& p : tets.points) points.push_back(float(0.5 + 0.05 * p.x + 0.04 * p.y - 0.03 * p.z));
    const auto cellValues = volume::gatherBrickValues(bricked, hashedCellField(tets.cellCount), mesh::FieldLocation::Cell);
    const auto pointValues = volume::gatherBrickValues(bricked, points, mesh::FieldLocation::Point);
    expectMatchesReference("traverse_tets", {&bricked, &cellValues, &pointValues, mesh::meshBounds(tets), 0.0f, 1.0f, 0.125f});
}

TEST_F(TraversalPass, SamplingChosenPerBrickMatchesTheReference) {
    const mesh::Mesh poly = mesh::generateMesh("gen:poly?cells=1200");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(poly, 400);
    ASSERT_GE(bricked.bricks.size(), 3u);
    std::vector<float> points;
    for (const glm::dvec3& p : poly.points) points.push_back(float(0.5 + 0.5 * std::sin(6.0 * p.x + 3.0 * p.z)));
    const auto cellValues = volume::gatherBrickValues(bricked, hashedCellField(poly.cellCount), mesh::FieldLocation::Cell);
    const auto pointValues = volume::gatherBrickValues(bricked, points, mesh::FieldLocation::Point);
    const Scene s{&bricked, &cellValues, &pointValues, mesh::meshBounds(poly), 0.0f, 1.0f, 0.125f};
    std::vector<volume::UnstructuredSampling> sampling;
    for (size_t b = 0; b < bricked.bricks.size(); ++b)
        sampling.push_back({b % 2 ? SamplingMode::Constant : SamplingMode::MeanValue, 0.0f});
    const scene::Camera camera = ray_setup_test::viewOf(s.box, {0.2f, 0.9f, -0.4f}, scene::Projection::Perspective);
    expectMatches("traverse_poly_per_brick", s, makeFrame(camera, transfer(s), 0.01f, volume::MarchMode::EmissionAbsorption, kSize, 1.0f / 255.0f), sampling);
}

// A loop budget below what one cell takes: every ray stops after each cell and waits for the
// next dispatch, so the picture comes from many resumed dispatches and must not change.
// Linear sampling starts from one dispatch per brick and layer, so the frame is rendered again
// with more until no ray is left waiting; the others start with enough.
void TraversalPass::expectResumedRaysMatchTheReference(const std::string& name, const mesh::Mesh& m,
                                                       uint32_t cellsPerBrick) {
    const WavyMesh wavy = wavyMesh(m, cellsPerBrick);
    const Scene s = wavy.scene();
    const FrameSetup setup = wavyFrame(s);
    for (const SamplingMode mode : {SamplingMode::Linear, SamplingMode::Constant, SamplingMode::MeanValue}) {
        const Budget budget{8, mode == SamplingMode::Linear ? 1u : 48u};
        Resumes resumes;
        expectMatches(name + "_resumed_" + std::to_string(int(mode)), s, setup,
                      std::vector(wavy.bricked.bricks.size(), volume::UnstructuredSampling{mode, 0.0f}), budget, &resumes);
        uint32_t deepest = 0;  // the last dispatch that left rays waiting, plus one
        for (uint32_t slot = 0; slot < resumes.dispatches.size(); ++slot)
            for (uint32_t d = 0; d < resumes.dispatches[slot]; ++d) {
                const size_t record = 4 * (size_t(slot) * resumes.recordsPerSlot + d);
                const uint32_t waiting = resumes.records[record + 3];
                if (waiting > 0) deepest = std::max(deepest, d + 1);
                EXPECT_EQ(resumes.records[record], (waiting + 63) / 64) << "slot " << slot << ", dispatch " << d;
                if (d + 1 == resumes.dispatches[slot]) {
                    EXPECT_EQ(waiting, 0u) << "slot " << slot << " left rays waiting";
                }
            }
        EXPECT_GE(deepest, 5u) << "rays should have waited for several dispatches";
        if (mode == SamplingMode::Linear) EXPECT_GE(resumes.frames, 4u) << "one dispatch grows to the 5+ needed";
        else EXPECT_EQ(resumes.frames, 1u);
    }
}

TEST_F(TraversalPass, RaysResumedAfterEveryCellMatchTheReference) {
    expectResumedRaysMatchTheReference("traverse_poly", mesh::generateMesh("gen:poly?cells=1200"), 500);
}

// The tetrahedron variant fetches the entry face again where a resumed ray carries on.
TEST_F(TraversalPass, TetrahedraResumedAfterEveryCellMatchTheReference) {
    expectResumedRaysMatchTheReference("traverse_tets", tsfsl_test::tetBlock(9, 8, 7, 0.25, 3), 800);
}

// The mesh boundary where rays enter and leave, drawn by each boundary style, in the
// tetrahedron variant (whose hit values come from the kept corners, its normals from the words).
TEST_F(TraversalPass, TetrahedraWithBoundaryStylesMatchTheReference) {
    const WavyMesh wavy = wavyMesh(tsfsl_test::tetBlock(9, 8, 7, 0.25, 3), 800);
    const Scene s = wavy.scene();
    const scene::Camera camera = ray_setup_test::viewOf(s.box, {0.4f, -0.8f, 0.45f}, scene::Projection::Perspective);
    for (const volume::BoundaryStyle style : {volume::BoundaryStyle::Silhouette, volume::BoundaryStyle::Shaded,
                                              volume::BoundaryStyle::ShadedBackSilhouetteFront}) {
        volume::MarchSettings settings;
        settings.step = float(glm::length(s.box.extent())) / 150.0f;
        settings.termination_transmittance = 1.0f / 255.0f;
        settings.boundary = style;
        for (const SamplingMode mode : {SamplingMode::Linear, SamplingMode::Constant})
            expectMatches("traverse_tets_boundary_" + std::to_string(int(style)) + "_" + std::to_string(int(mode)), s,
                          makeFrame(camera, transfer(s), settings, kSize),
                          std::vector(wavy.bricked.bricks.size(), volume::UnstructuredSampling{mode, 0.0f}));
    }
}

// On a tetrahedron the mean value interpolant is the linear one, so bricks of tetrahedra take
// no mean value sample and the mean value image is the linear image, the shader's and the
// reference's alike (the sums' own accuracy on tetrahedra: MeanValue.IsTheLinearInterpolantIn
// ATetrahedronUpToItsFacesAndEdges; in the shader, before it skipped them, asin and sin put
// them 1.8e-3 off near faces).
TEST_F(TraversalPass, MeanValueOnTetrahedraIsTheLinearImage) {
    const WavyMesh wavy = wavyMesh(tsfsl_test::tetBlock(9, 8, 7, 0.25, 3), 800);
    const Scene s = wavy.scene();
    const FrameSetup setup = wavyFrame(s);
    auto everyBrick = [&](SamplingMode mode) {
        return std::vector(wavy.bricked.bricks.size(), volume::UnstructuredSampling{mode, 0.0f});
    };
    const io::RgbaImage linear = referenceImage(s, setup, everyBrick(SamplingMode::Linear));
    const double tolerance = 5e-5, meanTolerance = 1e-6;
    testing::expectImagesMatch("mean_value_reference_is_linear", referenceImage(s, setup, everyBrick(SamplingMode::MeanValue)),
                               linear, tolerance, meanTolerance);
    testing::expectImagesMatch("mean_value_gpu_is_linear", gpuImage(s, setup, everyBrick(SamplingMode::MeanValue), kDeviceBudget),
                               linear, tolerance, meanTolerance);
}

TEST_F(TraversalPass, HotRoomDualTemperatureMatchesTheReference) {
    const mesh::Mesh& room = hotRoomDual();
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(room, 4000);
    const mesh::FieldData t = room.fields.load(room, "T", room.fields.timeSteps.back());
    const mesh::FieldData tPoints = mesh::cellToPoint(room, t, mesh::PointWeighting::Average);
    const auto cellValues = volume::gatherBrickValues(bricked, t.values, mesh::FieldLocation::Cell);
    const auto pointValues = volume::gatherBrickValues(bricked, tPoints.values, mesh::FieldLocation::Point);
    const auto [lo, hi] = std::minmax_element(t.values.begin(), t.values.end());
    expectMatchesReference("traverse_hotroom", {&bricked, &cellValues, &pointValues, mesh::meshBounds(room), *lo, *hi, 0.02f});
}

}  // namespace
}  // namespace facetray::unstructured_test
