// Renderer::setOptics, as the viewer uses it to edit the transfer function and the modes without
// rebuilding: a renderer built for optics A and given optics B renders what a renderer built for
// B renders, for every kind of renderer (structured, unstructured, hybrid with resampled bricks
// under a budget, splats, view layout with a line plot).
#include <gtest/gtest.h>

#include <stdexcept>

#include "job/renderer.h"
#include "job/unstructured_renderer.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"
#include "support/project_scene.h"

namespace facetray::job {
namespace {

// Other colours, opacities and (unless keepRange) a narrower window than the scene's.
void otherTransferFunction(scene::Scene& scene, bool keepRange = false) {
    scene::TransferFunction& t = scene.transfer;
    t.colors = {{0.0f, {0.9f, 0.8f, 0.1f}}, {0.35f, {0.1f, 0.7f, 0.3f}}, {1.0f, {0.6f, 0.1f, 0.8f}}};
    t.opacity = {{0.0f, 0.6f}, {0.2f, 0.0f}, {0.7f, 0.4f}, {1.0f, 0.1f}};
    if (keepRange) return;
    const float width = t.s_max - t.s_min;
    t.s_min += 0.15f * width;
    t.s_max -= 0.2f * width;
}

class OpticsChangeTest : public testing::GpuTest {
protected:
    scene::Scene load(const std::string& name, uint32_t width, uint32_t height) {
        return testing::projectScene(name, data_, width, height);
    }

    std::optional<std::string> data_;  // another data set for the scene

    // `original` (after `prepare`) is built and drawn once, then given the optics `change`
    // makes; a renderer built for the changed scene draws the expected frame.
    template <typename Change, typename Prepare>
    void expectChangedEqualsFresh(const std::string& label, const std::string& name, uint32_t width, uint32_t height,
                                  Change&& change, Prepare&& prepare) {
        scene::Scene original = load(name, width, height);
        prepare(original);
        std::unique_ptr<Renderer> renderer = makeRenderer(context(), original);  // fills in camera and range
        io::RgbaImage before;
        renderer->renderFrame(before, false);

        scene::Scene changed = original;
        change(changed);
        io::RgbaImage expected;
        makeRenderer(context(), changed)->renderFrame(expected, false);

        renderer->setOptics(changed);
        io::RgbaImage actual;
        renderer->renderFrame(actual, false);
        testing::expectImagesMatch("optics_change_" + label, actual, expected, 1e-5, 1e-7);
        // The change must show, or the comparison proves nothing.
        EXPECT_GT(testing::compareImages(before, actual, 0.02).pixelsOver, size_t(width) * height / 50) << label;
    }

    template <typename Change>
    void expectChangedEqualsFresh(const std::string& label, const std::string& name, uint32_t width, uint32_t height,
                                  Change&& change) {
        expectChangedEqualsFresh(label, name, width, height, change, [](scene::Scene&) {});
    }

    // A budget of `fraction` of what the scene's bricks take unbudgeted, under which some
    // bricks keep their cells and the others are resampled.
    double mixedBudgetMib(scene::Scene s, double fraction) {
        const std::unique_ptr<Renderer> full = makeRenderer(context(), s);
        const auto* unstructured = dynamic_cast<const UnstructuredRenderer*>(full.get());
        if (!unstructured) throw std::logic_error("not a mesh scene");
        s.render.gpu_budget_mib = fraction * double(unstructured->bricks().peakBytes()) / 1048576.0;
        const BrickCounts counts = makeRenderer(context(), s)->memory().bricks;
        EXPECT_GT(counts.unstructured, 0u);
        EXPECT_GT(counts.structured, 0u);
        return s.render.gpu_budget_mib;
    }
};

TEST_F(OpticsChangeTest, StructuredVolume) {
    expectChangedEqualsFresh("structured", "marschner_lobb.json", 48, 40, [](scene::Scene& s) { otherTransferFunction(s); });
}

TEST_F(OpticsChangeTest, StructuredVolumeCompositeMode) {
    expectChangedEqualsFresh("structured_mip", "marschner_lobb.json", 48, 40, [](scene::Scene& s) {
        s.render.mode = scene::CompositeMode::MaximumIntensity;
    });
}

TEST_F(OpticsChangeTest, PolyhedralMesh) {
    data_ = "gen:poly?cells=3000";  // small, for a quick test
    expectChangedEqualsFresh("poly", "gen_poly.json", 48, 40, [](scene::Scene& s) { otherTransferFunction(s); });
}

// From no boundary to a silhouette and the iso-surface mode: empty bricks now keep their shells.
TEST_F(OpticsChangeTest, PolyhedralMeshBoundaryAndIsoSurface) {
    data_ = "gen:poly?cells=3000";
    expectChangedEqualsFresh("poly_boundary", "gen_poly.json", 48, 40, [](scene::Scene& s) {
        s.render.mode = scene::CompositeMode::IsoSurface;
        s.render.boundary.style = scene::BoundaryStyle::Silhouette;
    });
}

// A new range changes the bricks' importance, so the plan under the budget is made again; the
// resampled bricks' empty-space occupancy follows the new opacities.
TEST_F(OpticsChangeTest, HybridBricksUnderABudget) {
    data_ = "gen:poly?cells=3000";
    scene::Scene bricked = load("gen_poly.json", 48, 40);
    bricked.render.max_cells_per_brick = 500;
    const double budget = mixedBudgetMib(bricked, 0.6);
    expectChangedEqualsFresh(
        "hybrid", "gen_poly.json", 48, 40, [](scene::Scene& s) { otherTransferFunction(s); },
        [&](scene::Scene& s) {
            s.render.max_cells_per_brick = 500;
            s.render.gpu_budget_mib = budget;
        });
}

// The same range: the plan stays, only the occupancy of the resampled bricks is made again;
// what was clear (skipped) under the old opacities is not under the new ones.
TEST_F(OpticsChangeTest, ResampledBricksKeepTheirPlan) {
    data_ = "gen:poly?cells=3000";
    expectChangedEqualsFresh(
        "resampled", "gen_poly.json", 48, 40, [](scene::Scene& s) { otherTransferFunction(s, true); },
        [](scene::Scene& s) {
            s.render.max_cells_per_brick = 500;
            s.render.all_resampled = true;
            s.transfer.opacity = {{0.0f, 0.0f}, {0.6f, 0.0f}, {1.0f, 0.9f}};
        });
}

// Bricks of DOI 0 are empty; without a boundary they are not drawn at all, with one their
// shells are made and drawn.
TEST_F(OpticsChangeTest, EmptyBricksGainTheirBoundary) {
    expectChangedEqualsFresh(
        "empty_bricks", "hotroom_warm_slow_air.json", 48, 40,
        [](scene::Scene& s) { s.render.boundary.style = scene::BoundaryStyle::Silhouette; },
        [](scene::Scene& s) {
            s.render.max_cells_per_brick = 1000;
            s.render.boundary.style = scene::BoundaryStyle::None;
        });
}

TEST_F(OpticsChangeTest, SplatOverview) {
    expectChangedEqualsFresh("splats", "hotroom_splat_overview.json", 48, 40,
                             [](scene::Scene& s) { otherTransferFunction(s); });
}

// The volume view and a parallel-coordinates plot: the background reaches the plot.
TEST_F(OpticsChangeTest, ViewLayout) {
    data_ = "gen:poly?cells=3000";
    expectChangedEqualsFresh("views", "gen_poly_views.json", 48, 40, [](scene::Scene& s) {
        otherTransferFunction(s);
        s.render.background = glm::vec3(0.4f, 0.3f, 0.2f);
    });
}

// Optics given while the camera moves (the low-quality picture) hold once it rests.
TEST_F(OpticsChangeTest, WhileAtLowQuality) {
    data_ = "gen:poly?cells=3000";
    scene::Scene original = load("gen_poly.json", 48, 40);
    std::unique_ptr<Renderer> renderer = makeRenderer(context(), original);
    scene::Scene changed = original;
    otherTransferFunction(changed);
    io::RgbaImage expected, actual;
    makeRenderer(context(), changed)->renderFrame(expected, false);
    renderer->setQuality(scene::Quality::Low);
    renderer->setOptics(changed);
    renderer->renderFrame(actual, false);
    renderer->setQuality(scene::Quality::High);
    renderer->renderFrame(actual, false);
    testing::expectImagesMatch("optics_change_low_quality", actual, expected, 1e-5, 1e-7);
}

// What a new renderer refuses, setOptics refuses too.
TEST_F(OpticsChangeTest, RefusesWhatANewRendererRefuses) {
    scene::Scene volume = load("marschner_lobb.json", 16, 16);
    std::unique_ptr<Renderer> structured = makeRenderer(context(), volume);
    volume.render.boundary.style = scene::BoundaryStyle::Silhouette;
    EXPECT_THROW(structured->setOptics(volume), std::runtime_error);
    EXPECT_THROW(makeRenderer(context(), volume), std::runtime_error);

    scene::Scene splats = load("hotroom_splat_overview.json", 16, 16);
    std::unique_ptr<Renderer> overview = makeRenderer(context(), splats);
    splats.render.mode = scene::CompositeMode::MaximumIntensity;
    EXPECT_THROW(overview->setOptics(splats), std::runtime_error);
}

}  // namespace
}  // namespace facetray::job
