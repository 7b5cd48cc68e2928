// Brick importance (thesis §2.3.1.2): how much a brick deserves its original cells when GPU
// memory is short. Three measures, each in [0, 1] and weighted equally: the mean DOI (the
// user's interest), and the entropies of the DOI and scalar histograms (information content).
// Plain C++; the memory manager (memory_manager.h) sorts bricks by it.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace facetray::volume {

inline constexpr uint32_t kImportanceHistogramBins = 32;

struct BrickImportance {
    float meanDoi = 0.0f;
    float doiEntropy = 0.0f;     // Shannon entropy of the DOI histogram over [0, 1], / log(bins)
    float scalarEntropy = 0.0f;  // the same for the scalar over the field's range
    float value() const { return (meanDoi + doiEntropy + scalarEntropy) / 3.0f; }
};

// The entropy of a histogram divided by log(bins): 0 when one bin holds everything, 1 when
// all bins hold the same count; 0 for an empty histogram.
float normalisedEntropy(std::span<const uint32_t> histogram);

// Over (scalar, DOI) pairs (a brick's cell or point values). Scalars are binned over
// scalarRange (values outside fall into the end bins); DOIs over [0, 1]. No values: all 0.
BrickImportance brickImportance(std::span<const glm::vec2> values, glm::vec2 scalarRange,
                                uint32_t bins = kImportanceHistogramBins);

}  // namespace facetray::volume
