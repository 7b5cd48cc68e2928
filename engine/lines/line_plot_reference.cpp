#include "lines/line_plot_reference.h"

#include <algorithm>

#include "lines/tensor_accumulation.h"
#include "lines/tensor_pyramid.h"

namespace facetray::lines {

uint32_t compositeLevels(uint32_t width, uint32_t height) { return std::min(fullPyramidLevels(width, height), 13u); }

float focusNoiseWeight(const LinePlotParams& params) { return params.focusWeight / (1.0f + params.focusWeight); }

FloatImage coherentNoise(const FloatImage& tensor, const LinePlotParams& params) {
    const std::vector<FloatImage> pyramid = tensorPyramid(tensor, compositeLevels(params.width, params.height));
    std::vector<FloatImage> anisotropy, noise;
    for (const FloatImage& level : pyramid) anisotropy.push_back(fractionalAnisotropy(level));
    for (uint32_t i = 0; i < std::min<uint32_t>(params.compositing.n, uint32_t(pyramid.size())); ++i)
        noise.push_back(diffuse(diffusionTensor(pyramid[i]),
                                whiteNoise(pyramid[i].width, pyramid[i].height, i + 1, params.diffusion.seed), params.diffusion));
    CompositingParams compositing = params.compositing;
    compositing.n = uint32_t(noise.size());
    return compositeNoise(anisotropy, noise, compositing);
}

FloatImage renderLinePlotReference(const std::vector<WeightedSegment>& pixelSegments, const LinePlotParams& params) {
    if (params.binnedSeries) {
        const TensorImages tensors = accumulateTensors(pixelSegments, params.width, params.height, true);
        return binnedSeriesImage(tensors.doi, tensors.directions, params.density, *params.binnedSeries);
    }
    const TensorImages tensors = accumulateTensors(pixelSegments, params.width, params.height);
    FloatImage S;
    switch (params.focusContext) {
        case FocusContext::ContextOnly: S = coherentNoise(tensors.context, params); break;
        case FocusContext::Blend: S = coherentNoise(blendTensors(tensors, 1.0f, params.focusWeight), params); break;
        case FocusContext::Separate:
            S = blendNoise(coherentNoise(tensors.context, params), coherentNoise(tensors.focus, params), focusNoiseWeight(params));
            break;
    }
    const FloatImage plot = densityImage(tensors.context, params.hasFocus ? tensors.doi : FloatImage(), params.density);
    return modulate(plot, S, params.gamma);
}

}  // namespace facetray::lines
