// Hybrid rendering under a memory budget (thesis §2.3): the budget as a hard limit on brick
// bytes, re-classification that keeps resident bricks, the GPU frame against the C++
// reference, invisible brick transitions, quality settings, progressive display and the
// resampled-brick view.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gpu/memory.h"
#include "job/hybrid_bricks.h"
#include "job/renderer.h"
#include "job/unstructured_renderer.h"
#include "mesh/generators/generate.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "volume/empty_space.h"
#include "volume/resampled_march_reference.h"
#include "volume/unstructured_reference.h"

namespace facetray::job {
namespace {

constexpr const char* kSceneJson = R"({
  "data": {"path": "gen:poly?cells=6000&seed=2", "field": "temperature", "time": "1"},
  "camera": {"position": [2.2, 1.6, 2.6], "focal_point": [0.5, 0.5, 0.5], "up": [0, 1, 0], "fov_deg": 30},
  "transfer_function": {"range": [300, 309], "colors": [[0, 0.2, 0.3, 0.8], [1, 0.9, 0.3, 0.1]],
                        "opacity": [[0, 0.05], [1, 0.9]], "unit_distance": 0.2},
  "render": {"size": [40, 40], "max_cells_per_brick": 1500, "boundary": {"style": "silhouette"}}
})";

// The scene's mesh takes 4.3 MiB unbudgeted and 1.5 MiB with every brick resampled: this
// budget mixes the two.
constexpr double kMixedBudgetMib = 3.0;

class HybridRendererTest : public testing::GpuTest {
protected:
    scene::Scene scene(double budgetMib = 0.0) {
        scene::Scene s = scene::parseScene(kSceneJson, std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes/test.json");
        s.render.gpu_budget_mib = budgetMib;
        return s;
    }
    std::unique_ptr<Renderer> renderer(scene::Scene& s) { return makeRenderer(context(), s); }
    io::RgbaImage frame(scene::Scene s) {
        io::RgbaImage image;
        renderer(s)->renderFrame(image, false);
        return image;
    }
};

// Brick inputs for HybridBricks straight from a generated mesh: point temperature for the
// traversal, cell pressure for splats, and a DOI that keeps a slab of the mesh.
struct Inputs {
    std::vector<volume::BrickValues> values, cells;
    std::vector<volume::UnstructuredSampling> sampling;
};

Inputs makeInputs(const mesh::Mesh& mesh, const mesh::bricks::BrickedMesh& bricked, float doiBelowX) {
    const mesh::FieldData temperature = mesh.fields.load(mesh, "temperature", "1");
    const mesh::FieldData pressure = mesh.fields.load(mesh, "pressure", "1");
    std::vector<float> pointDoi(mesh.points.size()), cellDoi(mesh.cellCount);
    for (size_t p = 0; p < mesh.points.size(); ++p) pointDoi[p] = mesh.points[p].x < doiBelowX ? 1.0f : 0.0f;
    const volume::CellShapes shapes = volume::cellShapes(mesh);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) cellDoi[c] = shapes.centre[c].x < doiBelowX ? 1.0f : 0.0f;
    Inputs in;
    in.values = volume::gatherBrickValues(bricked, temperature.values, mesh::FieldLocation::Point, pointDoi);
    in.cells = volume::gatherBrickValues(bricked, pressure.values, mesh::FieldLocation::Cell, cellDoi);
    in.sampling.assign(bricked.bricks.size(), volume::UnstructuredSampling{});
    return in;
}

TEST_F(HybridRendererTest, BudgetIsAHardLimitOnBrickBytes) {
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=6000&seed=2");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, 1500);
    const Inputs all = makeInputs(mesh, bricked, 2.0f), half = makeInputs(mesh, bricked, 0.3f);
    uint64_t unbudgeted = 0;
    {
        HybridBricks bricks(context(), bricked, volume::cellShapes(mesh), {});
        bricks.classify({all.values, all.sampling, all.cells, {300.0f, 309.0f}});
        unbudgeted = bricks.peakBytes();
        EXPECT_EQ(bricks.counts().unstructured, bricked.bricks.size());
    }
    for (const double fraction : {0.55, 0.7, 0.85}) {
        const uint64_t budget = uint64_t(fraction * double(unbudgeted));
        const VkDeviceSize before = gpu::AllocationCounter::current();
        gpu::AllocationCounter::resetPeak();
        HybridBricks bricks(context(), bricked, volume::cellShapes(mesh), {.budgetBytes = budget});
        bricks.classify({all.values, all.sampling, all.cells, {300.0f, 309.0f}});
        EXPECT_GT(bricks.counts().structured, 0u) << fraction;
        EXPECT_GT(bricks.counts().unstructured, 0u) << fraction;
        EXPECT_EQ(bricks.counts().empty, 0u);
        // Another DOI: most of the mesh of no interest, so some bricks become empty.
        bricks.classify({half.values, half.sampling, half.cells, {300.0f, 309.0f}});
        EXPECT_GT(bricks.counts().empty, 0u);
        EXPECT_GT(bricks.lastReuse().kept, 0u) << "bricks staying in their form stay resident";
        EXPECT_LE(gpu::AllocationCounter::peak() - before, budget) << fraction;
        EXPECT_LE(bricks.peakBytes(), budget) << fraction;
    }
}

TEST_F(HybridRendererTest, ReclassificationKeepsResidentBricks) {
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=6000&seed=2");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, 1500);
    const Inputs in = makeInputs(mesh, bricked, 2.0f);
    HybridBricks bricks(context(), bricked, volume::cellShapes(mesh), {.budgetBytes = 3000000});
    bricks.classify({in.values, in.sampling, in.cells, {300.0f, 309.0f}});
    const HybridBricks::Reuse first = bricks.lastReuse();
    EXPECT_EQ(first.kept, 0u);
    EXPECT_EQ(first.uploaded, bricked.bricks.size());
    EXPECT_EQ(first.resampled, bricks.counts().structured);
    // The same inputs again: nothing uploaded, nothing resampled.
    bricks.classify({in.values, in.sampling, in.cells, {300.0f, 309.0f}});
    EXPECT_EQ(bricks.lastReuse().kept, bricked.bricks.size());
    EXPECT_EQ(bricks.lastReuse().uploaded, 0u);
    EXPECT_EQ(bricks.lastReuse().resampled, 0u);
}

TEST_F(HybridRendererTest, BudgetedFrameMatchesTheReference) {
    scene::Scene s = scene(kMixedBudgetMib);
    auto r = renderer(s);
    const MemoryReport memory = r->memory();
    ASSERT_GT(memory.bricks.structured, 0u);
    ASSERT_GT(memory.bricks.unstructured, 0u);
    EXPECT_EQ(memory.budgetBytes, uint64_t(kMixedBudgetMib * 1048576.0));
    io::RgbaImage image, reference;
    r->renderFrame(image, false);
    r->renderReference(reference, 2);
    testing::expectImagesMatch("hybrid_budgeted", image, reference, 5e-4, 1e-5);
}

TEST_F(HybridRendererTest, EmptySpaceSkippingMatchesTheReference) {
    // No opacity in the lower half of the range: the resampled bricks have empty macro cells,
    // which march_resampled jumps over, as the reference does.
    scene::Scene s = scene(kMixedBudgetMib);
    s.transfer.opacity = {{0.0f, 0.0f}, {0.5f, 0.0f}, {1.0f, 0.9f}};
    auto r = renderer(s);
    const HybridBricks& bricks = dynamic_cast<const UnstructuredRenderer&>(*r).bricks();
    size_t empty = 0, occupied = 0;
    for (uint32_t b = 0; b < bricks.counts().unstructured + bricks.counts().structured; ++b) {
        const std::span<const uint32_t> words = bricks.occupancyWords(b);
        ASSERT_EQ(words.empty(), bricks.kind(b) != volume::BrickKind::Structured) << "brick " << b;
        if (words.empty()) continue;
        empty += size_t(std::count(words.begin() + 8, words.end(), 0u));
        occupied += size_t(std::count(words.begin() + 8, words.end(), 1u));
    }
    ASSERT_GT(empty, 0u);
    ASSERT_GT(occupied, 0u);
    io::RgbaImage image, reference;
    r->renderFrame(image, false);
    r->renderReference(reference, 2);
    testing::expectImagesMatch("hybrid_empty_space", image, reference, 5e-4, 1e-5);
}

TEST_F(HybridRendererTest, ResampledBricksWithNothingToSeeAreLeftOut) {
    // No opacity below 0.45 of the range: of the four resampled bricks (the cooler ones: the
    // warm ones are the more important and keep their cells) two have no macro cell that may be
    // visible and are left out of the frame, two are marched; the frame is still the reference's.
    scene::Scene s = scene(kMixedBudgetMib);
    s.render.boundary.style = scene::BoundaryStyle::None;
    s.transfer.opacity = {{0.0f, 0.0f}, {0.45f, 0.0f}, {1.0f, 0.9f}};
    auto r = renderer(s);
    const HybridBricks& bricks = dynamic_cast<const UnstructuredRenderer&>(*r).bricks();
    uint32_t hidden = 0, shown = 0;
    for (uint32_t b = 0; b < bricks.counts().unstructured + bricks.counts().structured; ++b) {
        if (bricks.kind(b) != volume::BrickKind::Structured) continue;
        ++(volume::anyMacroCellMayBeVisible(bricks.occupancyWords(b)) ? shown : hidden);
    }
    ASSERT_GT(hidden, 0u) << "a brick must hide everything, or the test proves nothing";
    ASSERT_GT(shown, 0u);
    // What a hidden brick would add, marched by the reference without skipping a macro cell: nothing.
    const auto& hybrid = dynamic_cast<const UnstructuredRenderer&>(*r);
    for (uint32_t b = 0; b < bricks.counts().unstructured + bricks.counts().structured; ++b) {
        if (bricks.kind(b) != volume::BrickKind::Structured || volume::anyMacroCellMayBeVisible(bricks.occupancyWords(b)))
            continue;
        const volume::MarchFrame& frame = hybrid.frame();
        volume::AccumulationImage alone(frame.mode_table_size.z, frame.mode_table_size.w);
        volume::renderResampledBrickReference(bricks.hostShell(b), bricks.downloadVoxels(b), bricks.params(b, false),
                                              frame, hybrid.transferTable(), s.render.depth_layers, alone);
        float largest = 0.0f;
        for (const glm::vec4& p : alone.pixels) largest = std::max({largest, p.r, p.g, p.b, p.a});
        EXPECT_LT(largest, 1e-6f) << "brick " << b;
    }
    io::RgbaImage image, reference;
    const FrameReport report = r->renderFrame(image, false);
    const auto marches = std::count_if(report.passes.begin(), report.passes.end(),
                                       [](const graph::PassTiming& p) { return p.name == "march_resampled"; });
    EXPECT_EQ(marches, long(shown) * s.render.depth_layers);
    r->renderReference(reference, 2);
    testing::expectImagesMatch("hybrid_hidden_resampled", image, reference, 5e-4, 1e-5);
}

TEST_F(HybridRendererTest, BricksTheTransferFunctionHidesLeaveTheirMemoryToOthers) {
    // No opacity below 0.8 of the range and no boundary: under the budget the bricks whose
    // values all lie below (two of the eight) are planned empty, like bricks of DOI 0, and
    // cost nothing.
    scene::Scene hiding = scene(kMixedBudgetMib), showing = scene(kMixedBudgetMib);
    hiding.render.boundary.style = showing.render.boundary.style = scene::BoundaryStyle::None;
    hiding.transfer.opacity = {{0.0f, 0.0f}, {0.8f, 0.0f}, {1.0f, 0.9f}};
    auto kinds = [](const Renderer& r) {
        const HybridBricks& bricks = dynamic_cast<const UnstructuredRenderer&>(r).bricks();
        const BrickCounts c = bricks.counts();
        std::vector<volume::BrickKind> out;
        for (uint32_t b = 0; b < c.unstructured + c.structured + c.empty; ++b) out.push_back(bricks.kind(b));
        return out;
    };
    auto count = [](const std::vector<volume::BrickKind>& k, volume::BrickKind kind) {
        return std::count(k.begin(), k.end(), kind);
    };
    auto r = renderer(hiding);
    auto fresh = renderer(showing);
    const std::vector<volume::BrickKind> hidingKinds = kinds(*r), showingKinds = kinds(*fresh);
    ASSERT_GT(count(hidingKinds, volume::BrickKind::Empty), 0) << "a brick must be hidden, or the test proves nothing";
    EXPECT_EQ(count(showingKinds, volume::BrickKind::Empty), 0);
    // What they leave keeps another brick's cells.
    EXPECT_GT(count(hidingKinds, volume::BrickKind::Unstructured), count(showingKinds, volume::BrickKind::Unstructured));
    EXPECT_LE(dynamic_cast<const UnstructuredRenderer&>(*r).bricks().peakBytes(), uint64_t(kMixedBudgetMib * 1048576.0));
    io::RgbaImage image, reference;
    r->renderFrame(image, false);
    r->renderReference(reference, 2);
    testing::expectImagesMatch("hybrid_hidden_unstructured", image, reference, 5e-4, 1e-5);

    // A transfer function that shows them again plans them again: as a renderer made with it.
    r->setOptics(showing);
    EXPECT_EQ(kinds(*r), showingKinds);
    io::RgbaImage shown, freshImage;
    r->renderFrame(shown, false);
    fresh->renderFrame(freshImage, false);
    testing::expectImagesMatch("hybrid_hidden_shown_again", shown, freshImage, 1e-6, 1e-7);
    r->setOptics(hiding);
    EXPECT_EQ(kinds(*r), hidingKinds);
}

// Whether a ray crosses the face two kD-leaf boxes share (a split plane clipped to both).
bool crossesSharedFace(const scene::Ray& ray, const mesh::Bounds& a, const mesh::Bounds& b) {
    for (int k = 0; k < 3; ++k) {
        const double plane = a.hi[k] == b.lo[k] ? a.hi[k] : b.hi[k] == a.lo[k] ? a.lo[k] : std::nan("");
        if (std::isnan(plane) || ray.direction[k] == 0.0f) continue;
        const double t = (plane - ray.origin[k]) / ray.direction[k];
        if (t <= 0.0) continue;
        bool inside = true;
        for (int j = 0; j < 3; ++j) {
            if (j == k) continue;
            const double x = ray.origin[j] + t * ray.direction[j];
            inside = inside && x >= std::max(a.lo[j], b.lo[j]) && x <= std::min(a.hi[j], b.hi[j]);
        }
        if (inside) return true;
    }
    return false;
}

bool hitsBox(const scene::Ray& ray, const mesh::Bounds& box) {
    double t0 = 0.0, t1 = 1e30;
    for (int k = 0; k < 3; ++k) {
        const double inverse = 1.0 / ray.direction[k];
        const double a = (box.lo[k] - ray.origin[k]) * inverse, b = (box.hi[k] - ray.origin[k]) * inverse;
        t0 = std::max(t0, std::min(a, b));
        t1 = std::min(t1, std::max(a, b));
    }
    return t0 < t1;
}

// Pixels of the transitions between kinds of bricks: those whose ray crosses a face shared by
// an unstructured and a resampled brick, and every pixel within `margin` of one.
struct TransitionMask {
    std::vector<bool> nearTransition;  // per pixel
    std::vector<bool> throughResampled;  // per pixel: the ray crosses a resampled brick's box
};

TransitionMask transitionMask(const mesh::bricks::BrickedMesh& bricked, const HybridBricks& bricks,
                              const scene::PackedCamera& camera, uint32_t width, uint32_t height, int margin) {
    std::vector<std::pair<uint32_t, uint32_t>> pairs;
    for (uint32_t a = 0; a < bricked.bricks.size(); ++a)
        for (uint32_t b = 0; b < bricked.bricks.size(); ++b)
            if (bricks.kind(a) == volume::BrickKind::Unstructured && bricks.kind(b) == volume::BrickKind::Structured)
                pairs.emplace_back(a, b);
    std::vector<bool> crossing(size_t(width) * height, false);
    TransitionMask mask{std::vector<bool>(crossing.size(), false), std::vector<bool>(crossing.size(), false)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const scene::Ray ray = scene::packedCameraRay(camera, x, y);
            for (auto [a, b] : pairs)
                if (crossesSharedFace(ray, bricked.bricks[a].box, bricked.bricks[b].box)) crossing[y * width + x] = true;
            for (uint32_t b = 0; b < bricked.bricks.size(); ++b)
                if (bricks.kind(b) == volume::BrickKind::Structured && hitsBox(ray, bricked.bricks[b].box))
                    mask.throughResampled[y * width + x] = true;
        }
    for (int y = 0; y < int(height); ++y)
        for (int x = 0; x < int(width); ++x)
            for (int dy = -margin; dy <= margin; ++dy)
                for (int dx = -margin; dx <= margin; ++dx) {
                    const int u = x + dx, v = y + dy;
                    if (u >= 0 && v >= 0 && u < int(width) && v < int(height) && crossing[size_t(v) * width + u])
                        mask.nearTransition[size_t(y) * width + x] = true;
                }
    return mask;
}

// Mean and largest RGBA difference of the pixels where `select` is true.
struct MaskedDifference {
    double mean = 0.0, largest = 0.0;
    size_t pixels = 0;
};

MaskedDifference maskedDifference(const io::RgbaImage& a, const io::RgbaImage& b, const std::vector<bool>& select) {
    MaskedDifference d;
    double sum = 0.0;
    for (size_t p = 0; p < select.size(); ++p) {
        if (!select[p]) continue;
        ++d.pixels;
        for (size_t c = 0; c < 4; ++c) {
            const double e = std::abs(double(a.pixels[4 * p + c]) - double(b.pixels[4 * p + c]));
            sum += e;
            d.largest = std::max(d.largest, e);
        }
    }
    d.mean = d.pixels ? sum / (4.0 * double(d.pixels)) : 0.0;
    return d;
}

TEST_F(HybridRendererTest, BrickTransitionsDoNotShow) {
    // Resampled finely, the structured bricks converge to the original cells: the march inside
    // the mesh and its sampling (the same step, window_and_step.w of the frame, in both
    // marchers) match the unstructured traversal's. Along the faces where an unstructured and a
    // resampled brick meet, a mix of the two then differs from the original by no more than
    // resampling every brick does there, and no more than elsewhere in the resampled bricks:
    // the transitions between brick types add nothing.
    scene::Scene original = scene();
    original.render.boundary.style = scene::BoundaryStyle::None;
    original.render.width = original.render.height = 64;
    scene::Scene fine = original, resampled = original, mixed = original;
    fine.render.all_resampled = true;
    fine.render.resample_scale = 4;
    resampled.render.all_resampled = true;
    mixed.render.gpu_budget_mib = kMixedBudgetMib;
    auto mixedRenderer = renderer(mixed);
    ASSERT_GT(mixedRenderer->memory().bricks.unstructured, 0u);
    ASSERT_GT(mixedRenderer->memory().bricks.structured, 0u);
    io::RgbaImage a, b, c, d;
    renderer(original)->renderFrame(a, false);
    renderer(fine)->renderFrame(b, false);
    renderer(resampled)->renderFrame(c, false);
    mixedRenderer->renderFrame(d, false);
    const testing::ImageDifference toFine = testing::compareImages(a, b, 0.0);
    const testing::ImageDifference toResampled = testing::compareImages(a, c, 0.0);
    ASSERT_GT(toResampled.meanError, 0.0) << "resampling must change something, or the test proves nothing";
    EXPECT_LT(toFine.meanError, toResampled.meanError) << "finer voxels come closer to the cells";
    // 0.13 at the worst pixel (with four depth layers that started at the
    // nearest entry, rays that left a brick's fringe more than three times lost the rest, and
    // the worst pixel was 0.04 off; walked to the box, one layer gives what eight gave then).
    EXPECT_LT(toFine.maxError, 0.15);

    const auto& hybrid = dynamic_cast<const UnstructuredRenderer&>(*mixedRenderer);
    const mesh::Mesh mesh = mesh::generateMesh("gen:poly?cells=6000&seed=2");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, mixed.render.max_cells_per_brick);
    ASSERT_EQ(bricked.bricks.size(), hybrid.bricks().counts().unstructured + hybrid.bricks().counts().structured);
    const TransitionMask mask = transitionMask(bricked, hybrid.bricks(), hybrid.camera(), 64, 64, 2);
    std::vector<bool> elsewhere(mask.nearTransition.size());
    for (size_t p = 0; p < elsewhere.size(); ++p) elsewhere[p] = mask.throughResampled[p] && !mask.nearTransition[p];
    const MaskedDifference mixedAtTransitions = maskedDifference(a, d, mask.nearTransition);
    const MaskedDifference resampledAtTransitions = maskedDifference(a, c, mask.nearTransition);
    const MaskedDifference mixedElsewhere = maskedDifference(a, d, elsewhere);
    ASSERT_GT(mixedAtTransitions.pixels, 64u * 64u / 10) << "the transitions cover part of the image";
    ASSERT_GT(mixedElsewhere.pixels, 64u * 64u / 20) << "so do the resampled bricks away from them";
    ASSERT_GT(mixedElsewhere.mean, 0.0);
    EXPECT_LE(mixedAtTransitions.largest, resampledAtTransitions.largest + 0.01);
    EXPECT_LE(mixedAtTransitions.mean, resampledAtTransitions.mean);
    // Rays near a transition cross resampled voxels for part of their way only; a seam would
    // raise their difference above that of rays through resampled bricks alone.
    constexpr double kTransitionFactor = 1.5;
    EXPECT_LE(mixedAtTransitions.mean, kTransitionFactor * mixedElsewhere.mean)
        << "near transitions " << mixedAtTransitions.mean << " over " << mixedAtTransitions.pixels
        << " pixels, elsewhere " << mixedElsewhere.mean << " over " << mixedElsewhere.pixels;
    const testing::ImageDifference toMixed = testing::compareImages(a, d, 0.0);
    EXPECT_LE(toMixed.maxError, toResampled.maxError + 0.01);
}

TEST_F(HybridRendererTest, ProgressiveDisplayEveryNBricks) {
    scene::Scene s = scene(kMixedBudgetMib);
    auto r = renderer(s);
    io::RgbaImage whole, progressive;
    r->renderFrame(whole, false);
    std::vector<uint32_t> done;
    uint32_t total = 0;
    double previousAlpha = -1.0;
    r->renderProgressive(progressive, 3, [&](const io::RgbaImage& partial, uint32_t bricksDone, uint32_t bricksTotal) {
        done.push_back(bricksDone);
        total = bricksTotal;
        double alpha = 0.0;
        for (size_t i = 3; i < partial.pixels.size(); i += 4) alpha += partial.pixels[i];
        EXPECT_GE(alpha, previousAlpha) << "each update adds bricks";
        previousAlpha = alpha;
    });
    ASSERT_GT(total, 3u);
    EXPECT_EQ(done.size(), (total + 2) / 3);
    for (size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i], std::min<uint32_t>(3 * uint32_t(i + 1), total));
    EXPECT_EQ(testing::compareImages(whole, progressive, 0.0).maxError, 0.0);
}

TEST_F(HybridRendererTest, LowQualityRendersHalfResolutionWithOneLayer) {
    scene::Scene low = scene();
    low.render.quality = scene::Quality::Low;
    low.render.sampling = scene::Sampling::MeanValue;
    const io::RgbaImage image = frame(low);
    ASSERT_EQ(image.width, 40u);
    ASSERT_EQ(image.height, 40u);
    for (uint32_t y = 0; y < 40; y += 2)
        for (uint32_t x = 0; x < 40; x += 2)
            for (uint32_t c = 0; c < 4; ++c) {
                const float v = image.pixels[(y * 40 + x) * 4 + c];
                EXPECT_EQ(image.pixels[(y * 40 + x + 1) * 4 + c], v);
                EXPECT_EQ(image.pixels[((y + 1) * 40 + x) * 4 + c], v);
            }
    const testing::ImageDifference d = testing::compareImages(image, frame(scene()), 0.0);
    EXPECT_GT(d.maxError, 0.0);
    EXPECT_LT(d.meanError, 0.05) << "the same picture, coarser";
}

TEST_F(HybridRendererTest, TintShowsResampledBricksOnly) {
    scene::Scene plain = scene(kMixedBudgetMib), tinted = scene(kMixedBudgetMib);
    tinted.render.tint_resampled = true;
    const io::RgbaImage a = frame(plain), b = frame(tinted);
    double redder = 0.0;
    for (size_t i = 0; i < a.pixels.size(); i += 4) redder += b.pixels[i] - a.pixels[i];
    EXPECT_GT(redder, 0.1);
    scene::Scene unbudgeted = scene(), unbudgetedTinted = scene();
    unbudgetedTinted.render.tint_resampled = true;
    EXPECT_EQ(testing::compareImages(frame(unbudgeted), frame(unbudgetedTinted), 0.0).maxError, 0.0);
}

TEST(HybridSceneKeys, BadValuesAreNamed) {
    const auto parse = [](const std::string& render) {
        return scene::parseScene(R"({"data": {"path": "gen:poly"}, "render": )" + render + "}", "bad.json");
    };
    EXPECT_EQ(parse(R"({"gpu_budget_mib": 12.5})").render.gpu_budget_mib, 12.5);
    EXPECT_EQ(parse(R"({"quality": "low"})").render.quality, scene::Quality::Low);
    for (const char* bad : {R"({"gpu_budget_mib": -1})", R"({"quality": "medium"})", R"({"resample_scale": 3})",
                            R"({"tint_resampled": 1})"}) {
        try {
            parse(bad);
            ADD_FAILURE() << bad;
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("render."), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace facetray::job
