// The transfer-function editor's operations without a window: every edit leaves a transfer
// function that validates (two or more points, increasing x in [0, 1], values in [0, 1], a
// non-empty range), and adding a point leaves the function as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "viewer/transfer_edits.h"

namespace {

using facetray::scene::ColorPoint;
using facetray::scene::OpacityPoint;
using facetray::scene::TransferFunction;
namespace viewer = facetray::viewer;

TransferFunction ramp() {
    TransferFunction t;
    t.colors = {{0.0f, {0.0f, 0.0f, 1.0f}}, {0.2f, {0.0f, 1.0f, 0.0f}}, {1.0f, {1.0f, 0.0f, 0.0f}}};
    t.opacity = {{0.1f, 0.0f}, {1.0f, 0.8f}};
    t.s_min = 10.0f;
    t.s_max = 20.0f;
    return t;
}

void expectSameFunction(const TransferFunction& a, const TransferFunction& b) {
    for (int i = 0; i <= 100; ++i) {
        const glm::vec4 u = a.evaluate(float(i) / 100.0f), v = b.evaluate(float(i) / 100.0f);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(u[c], v[c], 1e-6f) << "x " << i / 100.0 << " component " << c;
    }
}

TEST(TransferEdits, AddSplitsTheWidestGapAndKeepsTheFunction) {
    TransferFunction t = ramp();
    const TransferFunction before = t;
    EXPECT_EQ(viewer::addPoint(t.colors), 2u);  // [0.2, 1] is the widest gap
    EXPECT_FLOAT_EQ(t.colors[2].x, 0.6f);
    EXPECT_EQ(viewer::addPoint(t.opacity), 1u);  // [0.1, 1]
    EXPECT_FLOAT_EQ(t.opacity[1].x, 0.55f);
    t.validate();
    expectSameFunction(t, before);
}

TEST(TransferEdits, AddBeforeTheFirstPointTakesItsValue) {
    TransferFunction t = ramp();
    t.opacity = {{0.6f, 0.3f}, {0.7f, 0.9f}};
    EXPECT_EQ(viewer::addPoint(t.opacity), 0u);
    EXPECT_FLOAT_EQ(t.opacity[0].x, 0.3f);
    EXPECT_FLOAT_EQ(t.opacity[0].alpha, 0.3f);
    t.validate();
}

TEST(TransferEdits, RemoveKeepsTwoPoints) {
    TransferFunction t = ramp();
    EXPECT_TRUE(viewer::removePoint(t.colors, 1));
    ASSERT_EQ(t.colors.size(), 2u);
    EXPECT_FLOAT_EQ(t.colors[1].x, 1.0f);
    EXPECT_FALSE(viewer::removePoint(t.colors, 0));
    EXPECT_FALSE(viewer::removePoint(t.opacity, 1));
    EXPECT_FALSE(viewer::removePoint(t.opacity, 7));
    EXPECT_EQ(t.opacity.size(), 2u);
    t.validate();
}

TEST(TransferEdits, MoveStopsShortOfItsNeighbours) {
    TransferFunction t = ramp();
    EXPECT_TRUE(viewer::movePoint(t.colors, 1, 0.5f));
    EXPECT_FLOAT_EQ(t.colors[1].x, 0.5f);
    EXPECT_TRUE(viewer::movePoint(t.colors, 1, 1.5f));  // past the last point
    EXPECT_FLOAT_EQ(t.colors[1].x, 1.0f - viewer::kMinPointGap);
    EXPECT_TRUE(viewer::movePoint(t.colors, 1, -3.0f));  // past the first
    EXPECT_FLOAT_EQ(t.colors[1].x, viewer::kMinPointGap);
    EXPECT_TRUE(viewer::movePoint(t.colors, 0, -1.0f));  // the ends stay in [0, 1]
    EXPECT_FLOAT_EQ(t.colors[0].x, 0.0f);
    EXPECT_TRUE(viewer::movePoint(t.opacity, 1, 2.0f));
    EXPECT_FLOAT_EQ(t.opacity[1].x, 1.0f);
    EXPECT_FALSE(viewer::movePoint(t.opacity, 0, std::numeric_limits<float>::quiet_NaN()));
    EXPECT_FALSE(viewer::movePoint(t.opacity, 2, 0.5f));
    t.validate();
}

TEST(TransferEdits, MoveIsRefusedWithoutRoom) {
    std::vector<OpacityPoint> points = {{0.0f, 0.0f}, {0.0005f, 0.5f}, {0.001f, 1.0f}};
    EXPECT_FALSE(viewer::movePoint(points, 1, 0.3f));
    EXPECT_FLOAT_EQ(points[1].x, 0.0005f);
}

TEST(TransferEdits, ValuesAreClamped) {
    ColorPoint c{0.5f, glm::vec3(0.0f)};
    const float rgb[3] = {-0.5f, 0.25f, std::numeric_limits<float>::infinity()};
    viewer::setColor(c, rgb);
    EXPECT_EQ(c.rgb, glm::vec3(0.0f, 0.25f, 0.0f));  // not finite: 0
    OpacityPoint o{0.5f, 0.0f};
    viewer::setOpacity(o, 1.7f);
    EXPECT_FLOAT_EQ(o.alpha, 1.0f);
    viewer::setOpacity(o, std::nanf(""));
    EXPECT_FLOAT_EQ(o.alpha, 0.0f);
}

TEST(TransferEdits, RangeMustBeFiniteAndIncreasing) {
    TransferFunction t = ramp();
    EXPECT_TRUE(viewer::setRange(t, -1.0f, 3.0f));
    EXPECT_FALSE(viewer::setRange(t, 3.0f, 3.0f));
    EXPECT_FALSE(viewer::setRange(t, 4.0f, 3.0f));
    EXPECT_FALSE(viewer::setRange(t, 0.0f, std::numeric_limits<float>::infinity()));
    EXPECT_FLOAT_EQ(t.s_min, -1.0f);
    EXPECT_FLOAT_EQ(t.s_max, 3.0f);
    t.validate();
}

}  // namespace
