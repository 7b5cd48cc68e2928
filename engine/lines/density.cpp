#include "lines/density.h"

#include <algorithm>
#include <cmath>

namespace facetray::lines {

float normalisedDensity(float L, float maxL, DensityTransfer transfer) {
    if (!(L > 0.0f) || !(maxL > 0.0f)) return 0.0f;
    if (transfer == DensityTransfer::Linear) return std::min(1.0f, L / maxL);
    return std::min(1.0f, std::log1p(L) / std::log1p(maxL));
}

float maxLineCount(const FloatImage& tensor) {
    float maxL = 0.0f;
    for (size_t p = 0; p < tensor.pixelCount(); ++p) maxL = std::max(maxL, tensor.values[4 * p + 3]);
    return maxL;
}

FloatImage densityImage(const FloatImage& context, const FloatImage& doiSums, const DensityParams& params) {
    FloatImage out(context.width, context.height, 4);
    const float maxL = maxLineCount(context);
    for (size_t p = 0; p < out.pixelCount(); ++p) {
        const float L = context.values[4 * p + 3];
        const float v = normalisedDensity(L, maxL, params.transfer);
        glm::vec3 colour = params.transfer == DensityTransfer::Colour && L > 0.0f ? glm::vec3(params.colours.evaluate(v)) * v
                                                                                   : glm::vec3(v);
        if (!doiSums.values.empty() && L > 0.0f) {
            const glm::vec3 doi = glm::vec3(doiSums.values[4 * p], doiSums.values[4 * p + 1], doiSums.values[4 * p + 2]) / L;
            colour = fourLevelColour(colour, doi, params.doiColours, std::max(v, 0.25f));
        }
        colour = L > 0.0f ? colour : params.background;
        out.values[4 * p + 0] = colour.r;
        out.values[4 * p + 1] = colour.g;
        out.values[4 * p + 2] = colour.b;
        out.values[4 * p + 3] = 1.0f;
    }
    return out;
}

}  // namespace facetray::lines
