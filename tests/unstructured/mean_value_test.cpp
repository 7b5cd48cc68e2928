// Mean value interpolation, triangle by triangle (eq. 2.12): linear precision inside a
// cell, the vertex value at a vertex, barycentric values on a face.
#include <gtest/gtest.h>

#include "volume/unstructured_mean_value.h"

namespace facetray::volume {
namespace {

// The unit cube's 12 boundary triangles, wound outward.
std::vector<std::array<glm::vec3, 3>> cubeTriangles() {
    const glm::vec3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    std::vector<std::array<glm::vec3, 3>> tris;
    for (const auto& q : quads) {
        tris.push_back({c[q[0]], c[q[1]], c[q[2]]});
        tris.push_back({c[q[0]], c[q[2]], c[q[3]]});
    }
    return tris;
}

float field(const glm::vec3& p) { return 0.3f + 0.5f * p.x - 0.25f * p.y + 0.8f * p.z; }

// The scalar channel carries f, the DOI channel 1 - f: both are interpolated alike.
VertexValue interpolatePair(const glm::vec3& x, float orientation, float (*f)(const glm::vec3&)) {
    MeanValueSums sums;
    auto pair = [f](const glm::vec3& p) { return VertexValue(f(p), 1.0f - f(p)); };
    auto seen = [&](const glm::vec3& p) { return meanValueVertex(x, p, pair(p)); };
    for (const auto& t : cubeTriangles()) addMeanValueTriangle(sums, seen(t[0]), seen(t[1]), seen(t[2]), orientation, 1e-5f);
    return meanValueResult(sums, VertexValue(-100.0f));
}

float interpolate(const glm::vec3& x, float orientation, float (*f)(const glm::vec3&) = field) {
    const VertexValue v = interpolatePair(x, orientation, f);
    EXPECT_NEAR(v.x + v.y, 1.0f, 1e-5f) << "both channels take the same weights";
    return v.x;
}

TEST(MeanValue, ReproducesLinearFieldsInsideTheCellEitherOrientation) {
    for (const glm::vec3 x : {glm::vec3(0.5f), glm::vec3(0.1f, 0.8f, 0.3f), glm::vec3(0.02f, 0.5f, 0.97f)}) {
        EXPECT_NEAR(interpolate(x, 1.0f), field(x), 2e-5f);
        EXPECT_NEAR(interpolate(x, -1.0f), field(x), 2e-5f);
    }
}

TEST(MeanValue, TakesTheVertexValueAtAVertexAndBarycentricOnAFace) {
    EXPECT_FLOAT_EQ(interpolate(glm::vec3(1, 1, 1), 1.0f), field(glm::vec3(1, 1, 1)));
    EXPECT_NEAR(interpolate(glm::vec3(0.25f, 0.6f, 0.0f), 1.0f), field(glm::vec3(0.25f, 0.6f, 0.0f)), 1e-5f);
    EXPECT_NEAR(interpolate(glm::vec3(0.25f, 0.6f, 1e-6f), 1.0f), field(glm::vec3(0.25f, 0.6f, 0.0f)), 1e-4f);
}

TEST(MeanValue, CornerWeightsArePositiveSumToOneAndGrowTowardTheirCorner) {
    static glm::vec3 corner;
    auto indicator = [](const glm::vec3& p) { return p == corner ? 1.0f : 0.0f; };
    const glm::vec3 x(0.3f, 0.55f, 0.7f);
    float sum = 0.0f;
    for (float cx : {0.0f, 1.0f})
        for (float cy : {0.0f, 1.0f})
            for (float cz : {0.0f, 1.0f}) {
                corner = glm::vec3(cx, cy, cz);
                const float w = interpolate(x, 1.0f, indicator);
                EXPECT_GT(w, 0.0f);
                sum += w;
            }
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
    corner = glm::vec3(1.0f);
    float previous = 0.0f;
    for (float s = 0.1f; s < 0.95f; s += 0.1f) {
        const float v = interpolate(glm::vec3(s), 1.0f, indicator);
        EXPECT_GT(v, previous);
        EXPECT_LT(v, 1.0f);
        previous = v;
    }
}

TEST(MeanValue, FallsBackWhenWeightsCancel) {
    MeanValueSums sums;
    EXPECT_EQ(meanValueResult(sums, VertexValue(0.75f, 0.5f)), VertexValue(0.75f, 0.5f));
}

}  // namespace
}  // namespace facetray::volume
