// A drag in an attribute view becomes a range brush on the scene's feature tree, at the
// values the plot frame (render.size less the margin, plot y up) puts under the mouse; a drag
// with the outer interval widens it into a smooth brush; a click removes it, keeping the tree valid.
#include <tuple>

#include <gtest/gtest.h>

#include "doi/view_doi.h"
#include "viewer/view_brush.h"

namespace {

using facetray::doi::Criterion;
using facetray::doi::ViewCriterion;
using facetray::scene::LinePlotSpec;
using facetray::scene::Scene;
using facetray::viewer::applyViewBrush;
using facetray::viewer::BrushInterval;
using facetray::viewer::removeViewBrush;

// 96 x 80 pixels, margin 16: the plot spans x 16..80 and y 16..64 (64 x 48 pixels).
Scene twoViews(const std::string& view, std::vector<std::optional<std::pair<float, float>>> ranges) {
    Scene scene;
    scene.render.width = 96;
    scene.render.height = 80;
    LinePlotSpec spec;
    spec.view = view;
    spec.axes = {"pressure", "velocity_mag"};
    spec.ranges = std::move(ranges);
    spec.margin = 16.0f;
    scene.views = {std::nullopt, spec};
    return scene;
}

void expectSmooth(const Criterion& c, const std::string& field, std::pair<float, float> inner, std::pair<float, float> outer) {
    EXPECT_EQ(c.field, field);
    EXPECT_FLOAT_EQ(c.brush.innerLo, inner.first);
    EXPECT_FLOAT_EQ(c.brush.innerHi, inner.second);
    EXPECT_FLOAT_EQ(c.brush.outerLo, outer.first);
    EXPECT_FLOAT_EQ(c.brush.outerHi, outer.second);
}

void expectInterval(const Criterion& c, const std::string& field, float lo, float hi) {
    expectSmooth(c, field, {lo, hi}, {lo, hi});
}

// Every feature has a criterion and every view's criterion names what the tree has.
void expectValidTree(const Scene& scene) {
    EXPECT_NO_THROW(facetray::doi::validate(scene.doi));
    for (const auto& view : scene.views)
        if (view && view->viewCriterion) {
            EXPECT_NO_THROW(facetray::doi::validateView(scene.doi, *view->viewCriterion));
        }
}

TEST(ViewBrush, DragAlongAParallelCoordinatesAxis) {
    Scene scene = twoViews("parallel_coordinates", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    // Upwards from a quarter to three quarters of the plot height, beside the first axis.
    ASSERT_TRUE(applyViewBrush(scene, 1, {18.0f, 52.0f}, {18.0f, 28.0f}));
    ASSERT_EQ(scene.doi.features.size(), 1u);
    ASSERT_EQ(scene.doi.features[0].criteria.size(), 1u);
    expectInterval(scene.doi.features[0].criteria[0], "pressure", 0.25f, 0.75f);
    ASSERT_TRUE(scene.views[1]->viewCriterion);
    EXPECT_EQ(scene.views[1]->viewCriterion->feature, 0u);

    // Again on the same axis: the brush is replaced; on the second axis one is added.
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 16.0f}, {16.0f, 40.0f}));
    ASSERT_TRUE(applyViewBrush(scene, 1, {79.0f, 64.0f}, {79.0f, 40.0f}));
    ASSERT_EQ(scene.doi.features[0].criteria.size(), 2u);
    expectInterval(scene.doi.features[0].criteria[0], "pressure", 0.5f, 1.0f);
    expectInterval(scene.doi.features[0].criteria[1], "velocity_mag", 0.0f, 1.0f);

    // Between the axes, or not moving: nothing.
    EXPECT_FALSE(applyViewBrush(scene, 1, {48.0f, 20.0f}, {48.0f, 60.0f}));
    EXPECT_FALSE(applyViewBrush(scene, 1, {16.0f, 20.0f}, {16.0f, 20.0f}));
    // The volume view is not brushed.
    EXPECT_FALSE(applyViewBrush(scene, 0, {16.0f, 20.0f}, {16.0f, 60.0f}));
    EXPECT_EQ(scene.doi.features[0].criteria.size(), 2u);
}

TEST(ViewBrush, AViewWithCriteriaOfAnExistingFeatureAddsToThem) {
    Scene scene = twoViews("parallel_coordinates", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    scene.doi.features.resize(2);
    scene.doi.features[1].criteria.push_back({"temperature", "", {}});
    scene.views[1]->viewCriterion = facetray::doi::ViewCriterion{1, {}};
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 64.0f}, {16.0f, 16.0f}));
    ASSERT_EQ(scene.doi.features[1].criteria.size(), 2u);
    expectInterval(scene.doi.features[1].criteria[1], "pressure", 0.0f, 1.0f);
    EXPECT_TRUE(scene.views[1]->viewCriterion->criteria.empty());  // it still owns all of them
}

// A scatterplot's or a phase space's rectangle, drawn either way round.
TEST(ViewBrush, RectangleBrushesBothAttributes) {
    for (const auto& [kind, from, to] : {std::tuple("scatterplot", glm::vec2(32, 28), glm::vec2(64, 52)),
                                         std::tuple("phase_space", glm::vec2(64, 52), glm::vec2(32, 28))}) {
        SCOPED_TRACE(kind);
        Scene scene = twoViews(kind, {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
        ASSERT_TRUE(applyViewBrush(scene, 1, from, to));
        ASSERT_EQ(scene.doi.features.at(0).criteria.size(), 2u);
        expectInterval(scene.doi.features[0].criteria[0], "pressure", 0.25f, 0.75f);
        expectInterval(scene.doi.features[0].criteria[1], "velocity_mag", 0.5f, 1.5f);
        EXPECT_TRUE(scene.doi.features[0].criteria[0].time.empty());  // at the rendered time step
    }
}

TEST(ViewBrush, HistogramIntervalAlongItsAttribute) {
    Scene scene = twoViews("histogram", {std::pair(-1.0f, 1.0f), std::nullopt});
    scene.views[1]->axes = {"pressure"};
    scene.views[1]->ranges.resize(1);
    ASSERT_TRUE(applyViewBrush(scene, 1, {64.0f, 40.0f}, {32.0f, 10.0f}));
    expectInterval(scene.doi.features.at(0).criteria.at(0), "pressure", -0.5f, 0.5f);
}

// A drag in view 1 that must be refused with `message`.
void expectRefused(Scene scene, glm::vec2 from, glm::vec2 to, const std::string& message) {
    try {
        applyViewBrush(scene, 1, from, to);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
}

TEST(ViewBrush, AnAxisWithoutARangeIsNamed) {
    expectRefused(twoViews("parallel_coordinates", {std::nullopt, std::pair(0.0f, 2.0f)}), {16.0f, 20.0f}, {16.0f, 60.0f},
                  "views[1]: axis 'pressure' has no range");
}

// A time series over three steps: their columns lie at x = 16, 48 and 80.
Scene timeSeries() {
    Scene scene = twoViews("time_series", {std::pair(0.0f, 2.0f)});
    scene.views[1]->axes = {"pressure"};
    return scene;
}
const std::vector<std::string> kSteps = {"0", "0.5", "1"};

TEST(ViewBrush, TimeSeriesRectangleBrushesTheValueRangeAtTheStepsItCovers) {
    Scene scene = timeSeries();
    // x 30..84 covers the steps at 48 and 80; y 52..28 is a quarter to three quarters of [0, 2].
    ASSERT_TRUE(applyViewBrush(scene, 1, {30.0f, 52.0f}, {84.0f, 28.0f}, BrushInterval::Inner, kSteps));
    const auto& criteria = scene.doi.features.at(0).criteria;
    ASSERT_EQ(criteria.size(), 2u);
    expectInterval(criteria[0], "pressure", 0.5f, 1.5f);
    expectInterval(criteria[1], "pressure", 0.5f, 1.5f);
    EXPECT_EQ(criteria[0].time, "0.5");
    EXPECT_EQ(criteria[1].time, "1");

    // A vertical drag near a step brushes it alone; on a step already brushed it replaces that brush.
    ASSERT_TRUE(applyViewBrush(scene, 1, {20.0f, 64.0f}, {20.0f, 40.0f}, BrushInterval::Inner, kSteps));
    ASSERT_TRUE(applyViewBrush(scene, 1, {78.0f, 16.0f}, {78.0f, 40.0f}, BrushInterval::Inner, kSteps));
    ASSERT_EQ(criteria.size(), 3u);
    EXPECT_EQ(criteria[2].time, "0");
    expectInterval(criteria[2], "pressure", 0.0f, 1.0f);
    expectInterval(criteria[1], "pressure", 1.0f, 2.0f);
    expectInterval(criteria[0], "pressure", 0.5f, 1.5f);

    // Half way between two steps (16 pixels from each) reaches neither.
    EXPECT_FALSE(applyViewBrush(scene, 1, {32.0f, 64.0f}, {32.0f, 16.0f}, BrushInterval::Inner, kSteps));
    EXPECT_EQ(criteria.size(), 3u);
}

TEST(ViewBrush, TimeSeriesWithoutTimeStepsIsNamed) {
    expectRefused(timeSeries(), {30.0f, 52.0f}, {84.0f, 28.0f}, "views[1]: brushing a time series needs");
}

TEST(ViewBrush, OuterDragMakesTheBrushSmooth) {
    Scene scene = twoViews("parallel_coordinates", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    // Nothing to widen yet.
    EXPECT_FALSE(applyViewBrush(scene, 1, {16.0f, 64.0f}, {16.0f, 16.0f}, BrushInterval::Outer));
    EXPECT_TRUE(scene.doi.empty());
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 52.0f}, {16.0f, 28.0f}));  // inner [0.25, 0.75]
    // The outer interval is the drag joined with the inner one: a drag above the brush widens its top only.
    ASSERT_TRUE(applyViewBrush(scene, 1, {17.0f, 16.0f}, {17.0f, 40.0f}, BrushInterval::Outer));
    const Criterion& c = scene.doi.features.at(0).criteria.at(0);
    expectSmooth(c, "pressure", {0.25f, 0.75f}, {0.25f, 1.0f});
    // The DOI falls linearly from the inner interval's end to the outer one's.
    EXPECT_FLOAT_EQ(facetray::doi::brushDoi(c.brush, 0.875f), 0.5f);
    expectValidTree(scene);
    // Another axis without a brush is not widened.
    EXPECT_FALSE(applyViewBrush(scene, 1, {79.0f, 64.0f}, {79.0f, 16.0f}, BrushInterval::Outer));
    // A drag within the inner interval makes the brush binary again; a plain drag replaces it.
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 40.0f}, {16.0f, 41.0f}, BrushInterval::Outer));
    expectInterval(scene.doi.features[0].criteria[0], "pressure", 0.25f, 0.75f);
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 16.0f}, {16.0f, 64.0f}, BrushInterval::Outer));
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 40.0f}, {16.0f, 64.0f}));
    expectInterval(scene.doi.features[0].criteria[0], "pressure", 0.0f, 0.5f);
}

TEST(ViewBrush, OuterDragInEveryKindOfView) {
    // Scatterplot: a horizontal drag widens the x brush and leaves y alone.
    Scene scatter = twoViews("scatterplot", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    ASSERT_TRUE(applyViewBrush(scatter, 1, {32.0f, 28.0f}, {64.0f, 52.0f}));
    ASSERT_TRUE(applyViewBrush(scatter, 1, {16.0f, 40.0f}, {80.0f, 40.0f}, BrushInterval::Outer));
    expectSmooth(scatter.doi.features[0].criteria[0], "pressure", {0.25f, 0.75f}, {0.0f, 1.0f});
    expectInterval(scatter.doi.features[0].criteria[1], "velocity_mag", 0.5f, 1.5f);

    // Phase space: a rectangle widens both.
    Scene phase = twoViews("phase_space", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    ASSERT_TRUE(applyViewBrush(phase, 1, {32.0f, 28.0f}, {64.0f, 52.0f}));
    ASSERT_TRUE(applyViewBrush(phase, 1, {16.0f, 16.0f}, {80.0f, 64.0f}, BrushInterval::Outer));
    expectSmooth(phase.doi.features[0].criteria[0], "pressure", {0.25f, 0.75f}, {0.0f, 1.0f});
    expectSmooth(phase.doi.features[0].criteria[1], "velocity_mag", {0.5f, 1.5f}, {0.0f, 2.0f});

    // Histogram.
    Scene histogram = twoViews("histogram", {std::pair(-1.0f, 1.0f)});
    histogram.views[1]->axes = {"pressure"};
    ASSERT_TRUE(applyViewBrush(histogram, 1, {40.0f, 40.0f}, {56.0f, 40.0f}));  // [-0.25, 0.25]
    ASSERT_TRUE(applyViewBrush(histogram, 1, {16.0f, 40.0f}, {64.0f, 40.0f}, BrushInterval::Outer));
    expectSmooth(histogram.doi.features[0].criteria[0], "pressure", {-0.25f, 0.25f}, {-1.0f, 0.5f});

    // Time series: the brushes at the steps the rectangle covers, not the others.
    Scene series = timeSeries();
    ASSERT_TRUE(applyViewBrush(series, 1, {10.0f, 52.0f}, {84.0f, 28.0f}, BrushInterval::Inner, kSteps));
    ASSERT_TRUE(applyViewBrush(series, 1, {40.0f, 16.0f}, {84.0f, 64.0f}, BrushInterval::Outer, kSteps));
    const auto& criteria = series.doi.features.at(0).criteria;
    ASSERT_EQ(criteria.size(), 3u);
    expectInterval(criteria[0], "pressure", 0.5f, 1.5f);
    expectSmooth(criteria[1], "pressure", {0.5f, 1.5f}, {0.0f, 2.0f});
    expectSmooth(criteria[2], "pressure", {0.5f, 1.5f}, {0.0f, 2.0f});
    for (Scene* scene : {&scatter, &phase, &histogram, &series}) expectValidTree(*scene);
}

TEST(ViewBrush, ClickRemovesTheBrushOnTheAxisUnderIt) {
    Scene scene = twoViews("parallel_coordinates", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    EXPECT_FALSE(removeViewBrush(scene, 1, {16.0f, 40.0f}));  // nothing brushed yet
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 52.0f}, {16.0f, 28.0f}));
    ASSERT_TRUE(applyViewBrush(scene, 1, {80.0f, 52.0f}, {80.0f, 28.0f}));
    EXPECT_FALSE(removeViewBrush(scene, 1, {48.0f, 40.0f}));  // between the axes
    ASSERT_TRUE(removeViewBrush(scene, 1, {18.0f, 30.0f}));
    ASSERT_EQ(scene.doi.features.size(), 1u);
    ASSERT_EQ(scene.doi.features[0].criteria.size(), 1u);
    EXPECT_EQ(scene.doi.features[0].criteria[0].field, "velocity_mag");
    expectValidTree(scene);
    // The last criterion takes its feature along: no focus at all, as before the first brush.
    ASSERT_TRUE(removeViewBrush(scene, 1, {79.0f, 60.0f}));
    EXPECT_TRUE(scene.doi.empty());
    EXPECT_FALSE(scene.views[1]->viewCriterion);
    // Brushing again starts a new feature.
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 52.0f}, {16.0f, 28.0f}));
    EXPECT_EQ(scene.doi.features.size(), 1u);
    expectValidTree(scene);
}

TEST(ViewBrush, ClickRemovesTheViewsBrushesInEveryOtherKindOfView) {
    for (const std::string kind : {"scatterplot", "phase_space", "histogram", "time_series"}) {
        SCOPED_TRACE(kind);
        Scene scene = twoViews(kind, {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
        if (kind == "histogram" || kind == "time_series") {
            scene.views[1]->axes = {"pressure"};
            scene.views[1]->ranges.resize(1);
        }
        ASSERT_TRUE(applyViewBrush(scene, 1, {10.0f, 52.0f}, {84.0f, 28.0f}, BrushInterval::Inner, kSteps));
        ASSERT_EQ(scene.doi.features.size(), 1u);
        ASSERT_TRUE(removeViewBrush(scene, 1, {50.0f, 50.0f}));
        EXPECT_TRUE(scene.doi.empty());
        EXPECT_FALSE(scene.views[1]->viewCriterion);
    }
}

// Three views on two features: view 1 owns criterion 1 of feature 0, view 2 criterion 2 of it,
// view 3 all of feature 1 (criterion 0 of feature 0 belongs to no view).
Scene sharedTree() {
    Scene scene = twoViews("parallel_coordinates", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    scene.views.push_back(scene.views[1]);
    scene.views.push_back(scene.views[1]);
    scene.doi.features.resize(2);
    scene.doi.features[0].criteria = {{"temperature", "", {0, 1, 0, 1}}, {"pressure", "", {0, 1, 0, 1}},
                                      {"velocity_mag", "", {0, 1, 0, 1}}};
    scene.doi.features[1].criteria = {{"pressure", "", {0, 1, 0, 1}}};
    scene.views[1]->viewCriterion = ViewCriterion{0, {1}};
    scene.views[2]->viewCriterion = ViewCriterion{0, {2}};
    scene.views[3]->viewCriterion = ViewCriterion{1, {}};
    expectValidTree(scene);
    return scene;
}

TEST(ViewBrush, RemovalRenumbersTheOtherViewsCriteria) {
    Scene scene = sharedTree();
    ASSERT_TRUE(removeViewBrush(scene, 1, {16.0f, 40.0f}));  // view 1's pressure
    const auto& criteria = scene.doi.features.at(0).criteria;
    ASSERT_EQ(criteria.size(), 2u);
    EXPECT_EQ(criteria[0].field, "temperature");
    EXPECT_EQ(criteria[1].field, "velocity_mag");
    EXPECT_FALSE(scene.views[1]->viewCriterion);  // it owns nothing any more
    ASSERT_TRUE(scene.views[2]->viewCriterion);
    EXPECT_EQ(scene.views[2]->viewCriterion->criteria, std::vector<uint32_t>{1});  // still its velocity_mag
    expectValidTree(scene);
    // View 1 brushes again: a feature of its own.
    ASSERT_TRUE(applyViewBrush(scene, 1, {16.0f, 52.0f}, {16.0f, 28.0f}));
    EXPECT_EQ(scene.views[1]->viewCriterion->feature, 2u);
    expectValidTree(scene);
}

TEST(ViewBrush, RemovingAFeaturesLastCriterionRenumbersTheLaterFeatures) {
    Scene scene = sharedTree();
    scene.doi.features.erase(scene.doi.features.begin());  // view 3's feature becomes the first
    scene.views[1]->viewCriterion.reset();
    scene.views[2]->viewCriterion.reset();
    scene.views[3]->viewCriterion = ViewCriterion{0, {}};
    ASSERT_TRUE(applyViewBrush(scene, 1, {80.0f, 52.0f}, {80.0f, 28.0f}));  // view 1: feature 1
    ASSERT_EQ(scene.views[1]->viewCriterion->feature, 1u);
    ASSERT_TRUE(removeViewBrush(scene, 3, {16.0f, 40.0f}));  // feature 0 loses its only criterion
    ASSERT_EQ(scene.doi.features.size(), 1u);
    EXPECT_EQ(scene.doi.features[0].criteria.at(0).field, "velocity_mag");
    EXPECT_FALSE(scene.views[3]->viewCriterion);
    ASSERT_TRUE(scene.views[1]->viewCriterion);
    EXPECT_EQ(scene.views[1]->viewCriterion->feature, 0u);
    expectValidTree(scene);
}

}  // namespace
