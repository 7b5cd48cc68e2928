#include "volume/unstructured_mean_value.h"

#include <cmath>
#include <numbers>

namespace facetray::volume {

MeanValueVertex meanValueVertex(const glm::vec3& x, const glm::vec3& p, VertexValue f) {
    const float d = glm::length(p - x);
    return {(p - x) / d, d, f};
}

void addMeanValueTriangle(MeanValueSums& sums, const MeanValueVertex& v0, const MeanValueVertex& v1,
                          const MeanValueVertex& v2, float orientation, float vertexEpsilon) {
    if (sums.exact) return;
    const MeanValueVertex* v[3] = {&v0, &v1, &v2};
    float d[3];
    glm::vec3 u[3];
    VertexValue f[3];
    for (int i = 0; i < 3; ++i) {
        d[i] = v[i]->d;
        f[i] = v[i]->f;
        if (d[i] < vertexEpsilon) {
            sums.exact = true;
            sums.exactValue = f[i];
            return;
        }
        u[i] = v[i]->u;
    }
    // theta[i], the angle between the other two directions, from their chord l: its half
    // angle has the sine l / 2. theta by atan2 and every sine below from the half angles'
    // sines and cosines, in the shader too: llvmpipe's asin is too coarse for points near a
    // face (docs/performance.md, "Mean value sums near faces").
    float theta[3], halfSin[3], halfCos[3], sinTheta[3];
    for (int i = 0; i < 3; ++i) {
        const float l = glm::length(u[(i + 1) % 3] - u[(i + 2) % 3]);
        halfSin[i] = std::min(l * 0.5f, 1.0f);
        halfCos[i] = std::sqrt(std::max(0.0f, 1.0f - halfSin[i] * halfSin[i]));
        theta[i] = 2.0f * std::atan2(halfSin[i], halfCos[i]);
        sinTheta[i] = 2.0f * halfSin[i] * halfCos[i];
    }
    const float h = 0.5f * (theta[0] + theta[1] + theta[2]);
    if (std::numbers::pi_v<float> - h < kMeanValueAngleEpsilon) {
        // x lies on the triangle: 2D barycentric weights.
        VertexValue wf(0.0f);
        float ws = 0.0f;
        for (int i = 0; i < 3; ++i) {
            const float w = sinTheta[i] * d[(i + 2) % 3] * d[(i + 1) % 3];
            wf += w * f[i];
            ws += w;
        }
        sums.exact = true;
        sums.exactValue = ws > 0.0f ? wf / ws : (f[0] + f[1] + f[2]) / 3.0f;
        return;
    }
    // The sines of the dihedral angles from the spherical triangle's volume (det = sin(a) sin(b)
    // sin(C)), first order in x's distance to the plane where sqrt(1 - c^2) loses it to rounding.
    const float volume = glm::dot(glm::cross(u[0], u[1]), u[2]) * orientation;
    float c[3], s[3];
    for (int i = 0; i < 3; ++i) {
        const int next = (i + 1) % 3, prev = (i + 2) % 3;
        // sin(h) and sin(h - theta[i]), h the sum of the three half angles.
        const float sinPair = halfSin[next] * halfCos[prev] + halfCos[next] * halfSin[prev];
        const float cosPair = halfCos[next] * halfCos[prev] - halfSin[next] * halfSin[prev];
        const float sinH = sinPair * halfCos[i] + cosPair * halfSin[i];
        const float sinHMinusTheta = sinPair * halfCos[i] - cosPair * halfSin[i];
        const float sinSides = sinTheta[next] * sinTheta[prev];  // of the two sides meeting at u[i]
        c[i] = (2.0f * sinH * sinHMinusTheta) / sinSides - 1.0f;
        s[i] = volume / sinSides;
        if (!(std::abs(s[i]) > kMeanValueAngleEpsilon)) return;  // x in the plane, outside the triangle
    }
    for (int i = 0; i < 3; ++i) {
        const int next = (i + 1) % 3, prev = (i + 2) % 3;
        const float w = (theta[i] - c[next] * theta[prev] - c[prev] * theta[next]) / (d[i] * sinTheta[next] * s[prev]);
        sums.weightedValues += w * f[i];
        sums.weights += w;
    }
}

VertexValue meanValueResult(const MeanValueSums& sums, VertexValue fallback) {
    if (sums.exact) return sums.exactValue;
    const VertexValue value = sums.weightedValues / sums.weights;
    return std::isfinite(value.x) && std::isfinite(value.y) && std::abs(sums.weights) > 1.0e-30f ? value : fallback;
}

}  // namespace facetray::volume
