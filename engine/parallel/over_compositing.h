// The "over" operator of sort-last compositing (thesis eq. 2.8, 2.9 over whole images): two
// accumulation images (premultiplied colour, a = 1 - T) of consecutive stretches of every ray,
// the front one rendered from the eye to where the back one starts, combine as
//   back = front + (1 - front.a) * back        (per pixel, all four channels)
// which is what front-to-back compositing would have given over both stretches in one go.
// The operator is associative, not commutative: parts combine in the order the view meets them.
#pragma once

#include <cstddef>

namespace facetray::parallel {

// front, back: `pixels` RGBA pixels (4 floats each); the result is written into back.
void compositeOver(const float* front, float* back, size_t pixels);

}  // namespace facetray::parallel
