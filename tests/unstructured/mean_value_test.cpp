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

// On a tetrahedron the mean value interpolant is the linear one, also 5e-3 from its faces and
// edges, where an angle tolerance of 1e-3 once took points onto the face, 4e-3 off. (Closer than
// about 3e-3 of the face's size a point is still taken onto it: the on-face test compares
// pi - h, which shrinks with the square of the distance, with kMeanValueAngleEpsilon.)
TEST(MeanValue, IsTheLinearInterpolantInATetrahedronUpToItsFacesAndEdges) {
    const glm::vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};  // wound outward
    auto linear = [](const glm::vec3& q) { return 0.2f + 0.7f * q.x - 0.4f * q.y + 0.9f * q.z; };
    const float near = 5e-3f;
    for (const glm::vec3 x : {glm::vec3(0.25f), glm::vec3(0.3f, 0.3f, near), glm::vec3(0.5f, near, near),
                              glm::vec3(near, 0.4f, 0.2f), glm::vec3(0.33f, 0.33f, 0.34f - near),
                              glm::vec3(0.49f, 0.5f - near, near)}) {
        MeanValueSums sums;
        for (const auto& face : faces) {
            auto seen = [&](int i) { return meanValueVertex(x, p[i], VertexValue(linear(p[i]), 0.0f)); };
            addMeanValueTriangle(sums, seen(face[0]), seen(face[1]), seen(face[2]), 1.0f, 1e-6f);
        }
        EXPECT_NEAR(meanValueResult(sums, VertexValue(-100.0f)).x, linear(x), 1e-5f)
            << "at (" << x.x << ", " << x.y << ", " << x.z << ")";
    }
}

TEST(MeanValue, FallsBackWhenWeightsCancel) {
    MeanValueSums sums;
    EXPECT_EQ(meanValueResult(sums, VertexValue(0.75f, 0.5f)), VertexValue(0.75f, 0.5f));
}

}  // namespace
}  // namespace facetray::volume
