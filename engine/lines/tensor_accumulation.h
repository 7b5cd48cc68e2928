// Line rasterization into the line-orientation tensor (thesis §3.4.3.1): every pixel a line
// covers gains count * (vx², vx·vy, vy², 1) for the line's unit direction v, the context image
// that way, the focus image weighted also by the feature set's degree of interest (doi_s)
// interpolated along the line; and count * doi_c, count * doi_d, the sums the four-level
// colouring (§3.3.2.1) reads with the focus' L (count * doi_s) and L. Sums are kept in 32-bit integer fixed point (kTensorFixedPointScale units per line),
// as the GPU pass keeps them: integer addition is associative, so the result does not
// depend on the order lines arrive in.
//
// A line covers one pixel per column when it runs more along x than along y (one per row
// otherwise): the pixel whose centre column (row) it crosses, as Bresenham draws it, for the
// columns whose centres lie in [start, end), so that the segments of a polyline meet without
// covering their shared column twice. A line
// along x with a spread s of half a pixel or more covers, per column, the rows that
// [y - s, y + s] overlaps, each with the overlapping share of its weight (a parallelogram).
// Lines shorter than 1e-6 pixels have no direction and are left out.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "lines/binning.h"
#include "lines/float_image.h"

namespace facetray::lines {

// 8 fractional bits: a pixel holds up to 2^24 lines (16.7 million) before the sums overflow.
inline constexpr float kTensorFixedPointScale = 256.0f;

// The fixed-point units one contribution adds: round half up, as the shader does.
inline int32_t toFixedPoint(float value) {
    return int32_t(std::floor(value * kTensorFixedPointScale + 0.5f));
}

inline constexpr uint32_t kTensorSumsPerPixel = 10;
// With the direction fields of the binned time series (binned_time_series.h): count·v,
// count·doi_c·v, count·doi_d·v, count·doi_s·v (x, y each) after the ten.
inline constexpr uint32_t kTensorSumsWithDirections = 18;

// Pixel-space segments (toPixels) -> per pixel 10 integers (18 with directions): the context
// (Σvx², Σvxvy, Σvy², L), the focus (the same weighted by doi_s), Σ count·doi_c and
// Σ count·doi_d, then the direction fields, in fixed point.
std::vector<int32_t> accumulateTensorsFixed(const std::vector<WeightedSegment>& segments, uint32_t width, uint32_t height,
                                            bool directions = false);

struct TensorImages {
    FloatImage context;  // RGBA: Σ vx², Σ vx·vy, Σ vy², L
    FloatImage focus;    // the same, weighted by doi_s
    FloatImage doi;      // RGBA: Σ count·doi_c, Σ count·doi_d, Σ count·doi_s, L
    FloatImage directions;  // with directions: 8 channels, D, D_c, D_d, D_s (x, y each)
};
TensorImages tensorImagesFromFixed(const std::vector<int32_t>& sums, uint32_t width, uint32_t height, bool directions = false);
TensorImages accumulateTensors(const std::vector<WeightedSegment>& segments, uint32_t width, uint32_t height,
                               bool directions = false);

// Calls visit(x, y, t, share) for every pixel the segment covers, t in [0, 1] along it,
// share the part of the segment's weight the pixel gets (1 for a line).
template <typename Visit>
void forEachCoveredPixel(const WeightedSegment& s, uint32_t width, uint32_t height, Visit&& visit);

// Focus and context combined into one field before diffusion (eq. 3.15): the weighted mean
// of the two images with weights bContext and bFocus.
FloatImage blendTensors(const TensorImages& images, float bContext, float bFocus);

}  // namespace facetray::lines

#include "lines/tensor_accumulation_inl.h"
