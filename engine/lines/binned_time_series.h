// The binned time series of thesis §3.3.2.2 (Figure 3.4): the time-series lines of every bin
// (parallelograms, binning.h) accumulated into eight images (count C, the DOI sums of doi_c,
// doi_d, doi_s, and four direction fields: D of all lines, D_c, D_d, D_s weighted by each DOI),
// then post-processed in one step:
//   C' = density(C) * scale + offset (the density transfer of density.h), DOI'_k = (ΣcDOI_k / C)^gamma;
//   i_s: C', DOI'_s, DOI'_d, DOI'_c as height fields lit from above-left, the minimum of the
//        four diffuse terms (1 where flat);
//   i_c: the four-level colour (four_level.h) of the DOI' over white, modulated by C';
//   i_l: line integral convolution along the direction field D blended towards D_c, D_s, D_d
//        by alpha_c, alpha_s, alpha_d (eq. 3.1), of noise s = s_h lambda + s_l (1 - lambda) with
//        lambda = max(DOI'_s, DOI'_d) (eq. 3.2): fine noise where the DOI is high. s_h is the
//        black-and-white noise of diffusion.h per pixel, s_l the same per lowFrequency-wide
//        cell; the streamlet takes licSteps Euler steps of one pixel each way (nearest-pixel
//        directions) and its mean has its contrast restored: 0.5 + (mean - 0.5) sqrt(n) / 2;
//   out = (i_s w_s + 1 - w_s)(i_c w_c + 1 - w_c)(i_l w_l + 1 - w_l) (eq. 3.3); pixels without
//   lines keep the background.
// shaders/comp/lines_binned_series.comp is the same per pixel.
#pragma once

#include <cstdint>

#include "lines/density.h"
#include "lines/float_image.h"

namespace facetray::lines {

struct BinnedSeriesParams {
    float scale = 1.0f, offset = 0.0f;  // brightness of C'
    float gamma = 0.7f;                 // contrast of the DOI images
    float relief = 4.0f;                // height-field slope per unit of C' or DOI per pixel
    float ws = 0.7f, wc = 1.0f, wl = 0.7f;  // eq. 3.3
    uint32_t licSteps = 10;             // streamlet points each way, one pixel apart
    uint32_t lowFrequency = 4;          // the low-frequency noise is constant over cells this wide
    uint32_t seed = 1;
};

// doiSums: (Σc·doi_c, Σc·doi_d, Σc·doi_s, C) per pixel; directions: 8 channels (D, D_c, D_d,
// D_s, each x and y, summed count-weighted unit directions in pixels). RGBA, alpha 1.
FloatImage binnedSeriesImage(const FloatImage& doiSums, const FloatImage& directions, const DensityParams& density,
                             const BinnedSeriesParams& params);

}  // namespace facetray::lines
