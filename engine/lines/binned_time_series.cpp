#include "lines/binned_time_series.h"

#include <algorithm>
#include <cmath>

#include "lines/diffusion.h"
#include "lines/four_level.h"

namespace facetray::lines {

namespace {

// The noise levels of eq. 3.2, apart from the diffusion's pyramid levels 1-4.
constexpr uint32_t kHighFrequencyLevel = 100, kLowFrequencyLevel = 101;

glm::vec2 unitOrZero(glm::vec2 v) {
    const float length = std::sqrt(v.x * v.x + v.y * v.y);
    return length > 1e-6f ? v / length : glm::vec2(0.0f);
}

// The transformed images of one pixel: C' and (DOI'_c, DOI'_d, DOI'_s).
struct Transformed {
    float density;
    glm::vec3 doi;
};

}  // namespace

FloatImage binnedSeriesImage(const FloatImage& doiSums, const FloatImage& directions, const DensityParams& density,
                             const BinnedSeriesParams& params) {
    const int width = int(doiSums.width), height = int(doiSums.height);
    const float maxC = maxLineCount(doiSums);
    std::vector<Transformed> t(doiSums.pixelCount());
    for (size_t p = 0; p < t.size(); ++p) {
        const float* s = &doiSums.values[4 * p];
        const float C = s[3];
        t[p].density = std::clamp(normalisedDensity(C, maxC, density.transfer) * params.scale + params.offset, 0.0f, 1.0f);
        t[p].doi = C > 0.0f ? glm::vec3(std::pow(std::clamp(s[0] / C, 0.0f, 1.0f), params.gamma),
                                        std::pow(std::clamp(s[1] / C, 0.0f, 1.0f), params.gamma),
                                        std::pow(std::clamp(s[2] / C, 0.0f, 1.0f), params.gamma))
                            : glm::vec3(0.0f);
    }
    auto at = [&](int x, int y) -> const Transformed& {
        return t[size_t(std::clamp(y, 0, height - 1)) * width + size_t(std::clamp(x, 0, width - 1))];
    };
    // The DOI-blended direction field (eq. 3.1 weights on the four fields).
    std::vector<glm::vec2> field(t.size());
    for (size_t p = 0; p < t.size(); ++p) {
        const float* d = &directions.values[8 * p];
        const glm::vec3 doi = t[p].doi;
        glm::vec2 v = unitOrZero({d[0], d[1]});
        v = glm::mix(v, unitOrZero({d[2], d[3]}), std::clamp(doi.x - doi.z, 0.0f, 1.0f));
        v = glm::mix(v, unitOrZero({d[6], d[7]}), std::clamp(doi.z - doi.y, 0.0f, 1.0f));
        v = glm::mix(v, unitOrZero({d[4], d[5]}), std::clamp(doi.y, 0.0f, 1.0f));
        field[p] = unitOrZero(v);
    }
    const glm::vec3 light = glm::normalize(glm::vec3(-1.0f, 1.0f, 2.0f));
    FloatImage out(doiSums.width, doiSums.height, 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t p = size_t(y) * width + x;
            float* o = out.at(uint32_t(x), uint32_t(y));
            o[3] = 1.0f;
            if (!(doiSums.values[4 * p + 3] > 0.0f)) {
                o[0] = density.background.r, o[1] = density.background.g, o[2] = density.background.b;
                continue;
            }
            // i_s: the darkest of the four lit height fields.
            float shading = 1.0f;
            for (int k = 0; k < 4; ++k) {
                auto h = [&](int dx, int dy) {
                    const Transformed& n = at(x + dx, y + dy);
                    return k == 0 ? n.density : k == 1 ? n.doi.z : k == 2 ? n.doi.y : n.doi.x;
                };
                const float gx = (h(1, 0) - h(-1, 0)) * 0.5f * params.relief;
                const float gy = (h(0, 1) - h(0, -1)) * 0.5f * params.relief;  // rows grow down
                const glm::vec3 normal = glm::normalize(glm::vec3(-gx, gy, 1.0f));
                shading = std::min(shading, std::clamp(glm::dot(normal, light) / light.z, 0.0f, 1.0f));
            }
            // i_c: the four levels over white, dimmed by the density.
            const glm::vec3 colour = fourLevelColour(glm::vec3(1.0f), t[p].doi, density.doiColours, 1.0f) * t[p].density;
            // i_l: the streamlet through the pixel, both ways.
            const float lambda = std::max(t[p].doi.z, t[p].doi.y);
            auto noise = [&](int qx, int qy) {
                const float high = noiseValue(uint32_t(qx), uint32_t(qy), kHighFrequencyLevel, params.seed);
                const float low = noiseValue(uint32_t(qx) / params.lowFrequency, uint32_t(qy) / params.lowFrequency,
                                             kLowFrequencyLevel, params.seed);
                return high * lambda + low * (1.0f - lambda);
            };
            float sum = noise(x, y);
            int samples = 1;
            for (const float way : {1.0f, -1.0f}) {
                glm::vec2 q(float(x) + 0.5f, float(y) + 0.5f);
                for (uint32_t j = 0; j < params.licSteps; ++j) {
                    const glm::vec2 v = field[size_t(int(q.y)) * width + size_t(int(q.x))];
                    if (v == glm::vec2(0.0f)) break;
                    q += way * v;
                    if (!(q.x >= 0.0f && q.y >= 0.0f && q.x < float(width) && q.y < float(height))) break;
                    sum += noise(int(q.x), int(q.y));
                    ++samples;
                }
            }
            const float lic =
                std::clamp(0.5f + (sum / float(samples) - 0.5f) * std::sqrt(float(samples)) * 0.5f, 0.0f, 1.0f);
            const float luminance = (shading * params.ws + 1.0f - params.ws) * (lic * params.wl + 1.0f - params.wl);
            const glm::vec3 result = (colour * params.wc + glm::vec3(1.0f - params.wc)) * luminance;
            o[0] = result.r, o[1] = result.g, o[2] = result.b;
        }
    return out;
}

}  // namespace facetray::lines
