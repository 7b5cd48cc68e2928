#include <gtest/gtest.h>

#include <cmath>

#include "scene/transfer_function.h"

using namespace facetray::scene;

namespace {

TransferFunction coolWarm() {
    TransferFunction tf;
    tf.colors = {{0.0f, {0.0f, 0.0f, 1.0f}}, {0.5f, {1.0f, 1.0f, 1.0f}}, {1.0f, {1.0f, 0.0f, 0.0f}}};
    tf.opacity = {{0.2f, 0.0f}, {0.6f, 0.8f}};
    tf.s_min = 10.0f;
    tf.s_max = 20.0f;
    tf.unit_distance = 0.5f;
    return tf;
}

}  // namespace

TEST(TransferFunction, InterpolatesLinearlyAndClampsAtTheEnds) {
    const TransferFunction tf = coolWarm();
    const glm::vec4 quarter = tf.evaluate(0.25f);
    EXPECT_FLOAT_EQ(quarter.r, 0.5f);
    EXPECT_FLOAT_EQ(quarter.g, 0.5f);
    EXPECT_FLOAT_EQ(quarter.b, 1.0f);
    EXPECT_NEAR(quarter.a, 0.1f, 1e-6f);
    EXPECT_FLOAT_EQ(tf.evaluate(0.5f).g, 1.0f);
    EXPECT_NEAR(tf.evaluate(0.4f).a, 0.4f, 1e-6f);
    EXPECT_FLOAT_EQ(tf.evaluate(0.1f).a, 0.0f);   // before the first opacity point
    EXPECT_FLOAT_EQ(tf.evaluate(0.9f).a, 0.8f);   // after the last
    EXPECT_FLOAT_EQ(tf.evaluate(-3.0f).b, 1.0f);  // clamped below 0
    EXPECT_FLOAT_EQ(tf.evaluate(7.0f).r, 1.0f);
    EXPECT_FLOAT_EQ(tf.evaluate(7.0f).g, 0.0f);
}

TEST(TransferFunction, TableSamplesTheFunctionAndLookupInterpolatesBetweenEntries) {
    const TransferFunction tf = coolWarm();
    const std::vector<glm::vec4> table = tf.sampleTable(11);
    ASSERT_EQ(table.size(), 11u);
    for (size_t i = 0; i < table.size(); ++i) {
        const glm::vec4 expected = tf.evaluate(float(i) / 10.0f);
        EXPECT_NEAR(table[i].r, expected.r, 1e-6f);
        EXPECT_NEAR(table[i].a, expected.a, 1e-6f);
    }
    // Halfway between entries 3 (x = 0.3, a = 0.2) and 4 (x = 0.4, a = 0.4).
    EXPECT_NEAR(lookupTransferTable(table, 0.35f).a, 0.3f, 1e-6f);
    EXPECT_EQ(lookupTransferTable(table, 1.0f), table.back());
    EXPECT_EQ(lookupTransferTable(table, 0.0f), table.front());
    EXPECT_EQ(lookupTransferTable(table, 2.0f), table.back());
    EXPECT_THROW(tf.sampleTable(1), TransferFunctionError);
}

TEST(TransferFunction, WindowingMapsTheRangeOntoTheUnitInterval) {
    EXPECT_FLOAT_EQ(windowScalar(15.0f, 10.0f, 1.0f / 10.0f), 0.5f);
    EXPECT_FLOAT_EQ(windowScalar(5.0f, 10.0f, 1.0f / 10.0f), 0.0f);
    EXPECT_FLOAT_EQ(windowScalar(25.0f, 10.0f, 1.0f / 10.0f), 1.0f);
}

TEST(TransferFunction, OpacityCorrectionFollowsTheUnitDistance) {
    EXPECT_NEAR(correctOpacity(0.3f, 1.0f), 0.3f, 1e-6f);
    EXPECT_NEAR(correctOpacity(0.3f, 2.0f), 1.0f - 0.7f * 0.7f, 1e-6f);
    EXPECT_NEAR(correctOpacity(0.3f, 0.5f), 1.0f - std::sqrt(0.7f), 1e-6f);
    EXPECT_EQ(correctOpacity(0.0f, 0.25f), 0.0f);
    EXPECT_EQ(correctOpacity(1.0f, 0.25f), 1.0f);
    // Composing n steps of length d equals one step of length n d.
    const float a = correctOpacity(0.6f, 0.1f);
    EXPECT_NEAR(1.0f - std::pow(1.0f - a, 10.0f), 0.6f, 1e-5f);
}

TEST(TransferFunction, ValidateNamesTheBadPoint) {
    EXPECT_NO_THROW(coolWarm().validate());
    auto expectError = [](const TransferFunction& tf, const std::string& fragment) {
        try {
            tf.validate();
            FAIL() << "expected an error containing '" << fragment << "'";
        } catch (const TransferFunctionError& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    TransferFunction unsorted = coolWarm();
    unsorted.colors[2].x = 0.5f;
    expectError(unsorted, "colors point 2");
    TransferFunction empty = coolWarm();
    empty.opacity.clear();
    expectError(empty, "opacity list has no control points");
    TransferFunction bright = coolWarm();
    bright.opacity[1].alpha = 1.5f;
    expectError(bright, "opacity point 1");
    TransferFunction inverted = coolWarm();
    inverted.s_max = inverted.s_min;
    expectError(inverted, "range");
    TransferFunction no_distance = coolWarm();
    no_distance.unit_distance = 0.0f;
    expectError(no_distance, "unit_distance");
}

TEST(TransferFunction, AnEmptyFunctionHasNoTableButAClearError) {
    const TransferFunction empty;
    EXPECT_THROW(empty.sampleTable(), TransferFunctionError);
}
