// Scatterplots and histograms (the attribute views of thesis §3.2 beside the line plots),
// binned on the host at pixel resolution into the image the four-level colouring reads: per
// pixel (Σ count·doi_c, Σ count·doi_d, Σ count·doi_s, L), as the line accumulation's DOI sums.
//
// A scatterplot puts every row with finite values at its pixel (x and y normalised by their
// ranges inside the plot frame). A histogram draws one bar per bin (linear in the bin's count,
// the fullest bar the plot's height), its pixels stacked from the bottom in the order of the
// compositing: the share of doi_d (the feature), of doi_s - doi_d (the rest of the set), of
// max(doi_c - doi_s, 0) (this view alone), the rest context; each pixel holds one line (L = 1)
// of that level's pure DOI, so the compositing gives it that level's colour.
#pragma once

#include <cstdint>
#include <vector>

#include "lines/binning.h"
#include "lines/float_image.h"

namespace facetray::lines {

// view.axes: x, y. Errors name the table and the axis.
FloatImage scatterplotImage(const Table& table, const LineView& view, const std::vector<DoiTriple>& doi, const PlotFrame& frame);

// view.axes: the one column; `bins` bars over its range.
FloatImage histogramImage(const Table& table, const LineView& view, const std::vector<DoiTriple>& doi, uint32_t bins,
                          const PlotFrame& frame);

}  // namespace facetray::lines
