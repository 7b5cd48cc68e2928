// The four-level focus+context colouring (eq. 3.1): each level's colour where it alone
// applies, no colour for a level that only repeats another, and repeated alpha blending.
#include <gtest/gtest.h>

#include "lines/four_level.h"

namespace facetray::lines {
namespace {

void expectColour(glm::vec3 actual, glm::vec3 expected, const char* what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], 1e-6f) << what << " channel " << c;
}

TEST(FourLevel, EachLevelInItsColour) {
    const FourLevelColours colours;
    const glm::vec3 grey(0.4f);
    expectColour(fourLevelColour(grey, {0, 0, 0}, colours, 1.0f), grey, "context only");
    expectColour(fourLevelColour(grey, {1, 0, 0}, colours, 1.0f), colours.criterion, "this view only");
    expectColour(fourLevelColour(grey, {1, 1, 1}, colours, 0.5f), colours.feature * 0.5f, "the feature");
    expectColour(fourLevelColour(grey, {0, 0, 1}, colours, 1.0f), colours.set, "another feature of the set");
}

TEST(FourLevel, RedundantLevelsAddNoColour) {
    const FourLevelColours colours;
    const glm::vec3 grey(0.4f);
    // Selected in this view and by another feature: doi_s covers doi_c, no yellow mixes in.
    expectColour(fourLevelColour(grey, {1, 0, 1}, colours, 1.0f), colours.set, "c under s");
    // Half selected by the feature alone (doi_s = doi_d): red over grey, no green.
    expectColour(fourLevelColour(grey, {0.5f, 0.5f, 0.5f}, colours, 1.0f), glm::mix(grey, colours.feature, 0.5f), "d = s");
}

TEST(FourLevel, RepeatedAlphaBlendingInOrder) {
    const FourLevelColours colours;
    const glm::vec3 grey(0.2f);
    // alpha_c = 0.8 - 0.5, alpha_s = 0.5 - 0.25, alpha_d = 0.25.
    glm::vec3 expected = grey * 0.7f + colours.criterion * 0.3f;
    expected = expected * 0.75f + colours.set * 0.25f;
    expected = expected * 0.75f + colours.feature * 0.25f;
    expectColour(fourLevelColour(grey, {0.8f, 0.25f, 0.5f}, colours, 1.0f), expected, "mixed");
}

}  // namespace
}  // namespace facetray::lines
