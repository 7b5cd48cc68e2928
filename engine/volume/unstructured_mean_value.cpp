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
    float theta[3];
    for (int i = 0; i < 3; ++i) {
        const float l = glm::length(u[(i + 1) % 3] - u[(i + 2) % 3]);
        theta[i] = 2.0f * std::asin(std::min(l * 0.5f, 1.0f));
    }
    const float h = 0.5f * (theta[0] + theta[1] + theta[2]);
    if (std::numbers::pi_v<float> - h < kMeanValueAngleEpsilon) {
        // x lies on the triangle: 2D barycentric weights.
        VertexValue wf(0.0f);
        float ws = 0.0f;
        for (int i = 0; i < 3; ++i) {
            const float w = std::sin(theta[i]) * d[(i + 2) % 3] * d[(i + 1) % 3];
            wf += w * f[i];
            ws += w;
        }
        sums.exact = true;
        sums.exactValue = ws > 0.0f ? wf / ws : (f[0] + f[1] + f[2]) / 3.0f;
        return;
    }
    const float sign = glm::dot(glm::cross(u[0], u[1]), u[2]) * orientation < 0.0f ? -1.0f : 1.0f;
    const float sinH = std::sin(h);
    float c[3], s[3];
    for (int i = 0; i < 3; ++i) {
        const float sinNext = std::sin(theta[(i + 1) % 3]), sinPrev = std::sin(theta[(i + 2) % 3]);
        c[i] = (2.0f * sinH * std::sin(h - theta[i])) / (sinNext * sinPrev) - 1.0f;
        s[i] = sign * std::sqrt(std::max(0.0f, 1.0f - c[i] * c[i]));
        if (!(std::abs(s[i]) > kMeanValueAngleEpsilon)) return;  // x in the plane, outside the triangle
    }
    for (int i = 0; i < 3; ++i) {
        const int next = (i + 1) % 3, prev = (i + 2) % 3;
        const float w = (theta[i] - c[next] * theta[prev] - c[prev] * theta[next]) /
                        (d[i] * std::sin(theta[next]) * s[prev]);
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
