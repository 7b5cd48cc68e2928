// The plain line-density picture (Figure 3.13, top row) from the tensor image's L: grey by a
// linear or logarithmic map of L / Lmax, or a colour map of the logarithmic value; pixels the
// focus passes through are coloured by the four-level scheme (four_level.h) from their mean
// doi_c, doi_d and doi_s, the level colours scaled by the density (at least a quarter).
#pragma once

#include <glm/glm.hpp>

#include "lines/float_image.h"
#include "lines/four_level.h"
#include "scene/transfer_function.h"

namespace facetray::lines {

enum class DensityTransfer { Linear, Log, Colour };

struct DensityParams {
    DensityTransfer transfer = DensityTransfer::Log;
    scene::TransferFunction colours;  // for Colour: colours over the logarithmic density
    glm::vec3 background{0.0f};
    FourLevelColours doiColours;
};

// The normalised density in [0, 1] of a pixel holding L lines, the busiest holding maxL.
float normalisedDensity(float L, float maxL, DensityTransfer transfer);

// RGBA (alpha 1) from the context tensor image and the DOI sums (Σc·doi_c, Σc·doi_d,
// Σc·doi_s, L; empty: no focus).
FloatImage densityImage(const FloatImage& context, const FloatImage& doiSums, const DensityParams& params);

float maxLineCount(const FloatImage& tensor);

}  // namespace facetray::lines
