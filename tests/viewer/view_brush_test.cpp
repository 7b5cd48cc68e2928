// A drag in an attribute view becomes a range brush on the scene's feature tree, at the
// values the plot frame (render.size less the margin, plot y up) puts under the mouse.
#include <gtest/gtest.h>

#include "viewer/view_brush.h"

namespace {

using facetray::scene::LinePlotSpec;
using facetray::scene::Scene;
using facetray::viewer::applyViewBrush;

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

void expectInterval(const facetray::doi::Criterion& c, const std::string& field, float lo, float hi) {
    EXPECT_EQ(c.field, field);
    EXPECT_FLOAT_EQ(c.brush.innerLo, lo);
    EXPECT_FLOAT_EQ(c.brush.innerHi, hi);
    EXPECT_FLOAT_EQ(c.brush.outerLo, lo);
    EXPECT_FLOAT_EQ(c.brush.outerHi, hi);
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

TEST(ViewBrush, ScatterplotRectangleBrushesBothAttributes) {
    Scene scene = twoViews("scatterplot", {std::pair(0.0f, 1.0f), std::pair(0.0f, 2.0f)});
    ASSERT_TRUE(applyViewBrush(scene, 1, {32.0f, 28.0f}, {64.0f, 52.0f}));
    ASSERT_EQ(scene.doi.features.at(0).criteria.size(), 2u);
    expectInterval(scene.doi.features[0].criteria[0], "pressure", 0.25f, 0.75f);
    expectInterval(scene.doi.features[0].criteria[1], "velocity_mag", 0.5f, 1.5f);
}

TEST(ViewBrush, HistogramIntervalAlongItsAttribute) {
    Scene scene = twoViews("histogram", {std::pair(-1.0f, 1.0f), std::nullopt});
    scene.views[1]->axes = {"pressure"};
    scene.views[1]->ranges.resize(1);
    ASSERT_TRUE(applyViewBrush(scene, 1, {64.0f, 40.0f}, {32.0f, 10.0f}));
    expectInterval(scene.doi.features.at(0).criteria.at(0), "pressure", -0.5f, 0.5f);
}

TEST(ViewBrush, AnAxisWithoutARangeIsNamed) {
    Scene scene = twoViews("parallel_coordinates", {std::nullopt, std::pair(0.0f, 2.0f)});
    try {
        applyViewBrush(scene, 1, {16.0f, 20.0f}, {16.0f, 60.0f});
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("views[1]: axis 'pressure' has no range"), std::string::npos) << e.what();
    }
}

}  // namespace
