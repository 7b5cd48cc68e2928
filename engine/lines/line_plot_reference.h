// The whole line-plot frame in plain C++, pass by pass as the GPU runs it: the tensor image,
// its pyramid with D and anisotropy per level, the diffused noise of the first n levels, their
// composite S and the density picture modulated by S.
#pragma once

#include <vector>

#include <optional>

#include "lines/binned_time_series.h"
#include "lines/binning.h"
#include "lines/density.h"
#include "lines/diffusion.h"
#include "lines/noise_compositing.h"

namespace facetray::lines {

// How the focus enters the noise (§3.4.3.5): not at all (the context's field alone), blended
// into one field before diffusion (eq. 3.15), or through a pipeline of its own whose S is
// blended with the context's.
enum class FocusContext { ContextOnly, Blend, Separate };

struct LinePlotParams {
    uint32_t width = 512, height = 512;
    DensityParams density;
    DiffusionParams diffusion;
    CompositingParams compositing;
    float gamma = 0.85f;
    bool hasFocus = false;
    FocusContext focusContext = FocusContext::ContextOnly;
    float focusWeight = 1.0f;  // b of the focus; the context's is 1
    // The binned time series (§3.3.2.2) instead of coherent noise.
    std::optional<BinnedSeriesParams> binnedSeries;
};

// The weight of the focus' S where each subset has its own pipeline: b / (1 + b).
float focusNoiseWeight(const LinePlotParams& params);

// S (eq. 3.12) of one tensor image: pyramid, diffused noise of the first n levels, composite.
FloatImage coherentNoise(const FloatImage& tensor, const LinePlotParams& params);

// The pyramid levels a plot composites: the full pyramid, at most kMaxCompositeLevels.
uint32_t compositeLevels(uint32_t width, uint32_t height);

FloatImage renderLinePlotReference(const std::vector<WeightedSegment>& pixelSegments, const LinePlotParams& params);

}  // namespace facetray::lines
