// Binning after Novotny and Hauser (thesis §3.3.2.2, §3.4.4.1): the segments of a group are
// counted in a binmap, a 2D histogram over the values at their two ends, with DOI binmaps
// summing the degree of interest at each end; every non-empty bin becomes one segment from
// bin centre to bin centre, weighted by its count and carrying the bins' mean DOI. The exact
// mode keeps every segment (count 1), for small data and to bound the binning error.
#pragma once

#include <cstdint>
#include <vector>

#include "lines/line_sources.h"

namespace facetray::lines {

// One line to draw: plot-space ends (or pixel ends, after toPixels), how many input segments
// it stands for, and their mean degrees of interest at each end. A binned line also carries
// half its bin's height (`spread`): where that is half a pixel or more it is drawn as the
// parallelogram its bin covers (thesis §3.3.2.2), not as a line whose neighbours leave gaps.
// 48 bytes, as the GPU reads it.
struct WeightedSegment {
    float x0, y0, x1, y1;
    float count;
    DoiTriple doi0, doi1;
    float spread = 0.0f;
};
static_assert(sizeof(WeightedSegment) == 48);

// The most bins per coordinate: a dense binmap of 4096 x 4096 cells per thread.
inline constexpr uint32_t kMaxBins = 4096;

// A group whose ends lie on fixed x (an axis pair, a time step pair): bins x bins cells over
// (y0, y1), bin (i, j) at index j * bins + i. With a focus, the six DOI binmaps of §3.3.2.2:
// the three degrees of interest summed at either end.
struct Binmap {
    uint32_t bins = 0;
    std::vector<uint32_t> counts;
    std::vector<DoiTriple> doiSum0, doiSum1;
};

// Items with a non-finite coordinate are skipped; values outside the range clamp to the
// first or last bin. Throws for a group whose x varies (use binSegments).
Binmap binAxisPair(const SegmentGroup& group, uint32_t bins);

struct BinningStats {
    size_t inputSegments = 0;  // finite segments binned
    size_t outputSegments = 0;  // non-empty bins
};

// Every group binned (bins per free coordinate; groups whose x varies, as in phase space,
// bin all four end coordinates), one weighted segment per non-empty bin.
std::vector<WeightedSegment> binSegments(const std::vector<SegmentGroup>& groups, uint32_t bins, BinningStats* stats = nullptr);

// Every finite segment as it is, with count 1.
std::vector<WeightedSegment> exactSegments(const std::vector<SegmentGroup>& groups);

// Where plot space lands in a width x height image: a margin of `margin` pixels on every
// side, y up in the plot and rows top to bottom in the image.
struct PlotFrame {
    uint32_t width = 0, height = 0;
    float margin = 0.0f;
};
std::vector<WeightedSegment> toPixels(std::vector<WeightedSegment> segments, const PlotFrame& frame);

}  // namespace facetray::lines
