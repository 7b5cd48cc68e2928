// A 1D RGBA transfer function from control points over the normalised scalar range
// [0, 1], in VTK's conventions: colours interpolate linearly in RGB like
// vtkColorTransferFunction, opacities like vtkPiecewiseFunction, both clamped to their
// end values outside the first and last point. Renderers use it as a sampled table.
#pragma once

#include <span>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

namespace facetray::scene {

struct ColorPoint {
    float x;
    glm::vec3 rgb;
};

struct OpacityPoint {
    float x;
    float alpha;
};

class TransferFunctionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr size_t kDefaultTransferTableSize = 1024;

struct TransferFunction {
    std::vector<ColorPoint> colors;
    std::vector<OpacityPoint> opacity;
    // The scalar window [s_min, s_max] mapped onto [0, 1] (thesis Table 2.2).
    float s_min = 0.0f;
    float s_max = 1.0f;
    // World length over which an opacity is reached (VTK's scalar opacity unit distance).
    float unit_distance = 1.0f;

    // Throws TransferFunctionError naming the offending point (by index) or value: empty
    // lists, x not strictly increasing, non-finite values, colours or opacities outside
    // [0, 1], s_max <= s_min, unit_distance <= 0.
    void validate() const;

    // Colour and opacity at normalised position x (not premultiplied).
    glm::vec4 evaluate(float x) const;

    // `entries` samples (at least 2), entry i at x = i / (entries - 1).
    // Throws TransferFunctionError when either point list is empty.
    std::vector<glm::vec4> sampleTable(size_t entries = kDefaultTransferTableSize) const;
};

// s_win = clamp01((s - s_min) / (s_max - s_min)), written with the reciprocal of the
// window width so that every implementation performs the same correctly rounded
// operations (GPU division is not).
float windowScalar(float s, float s_min, float inverse_window_width);

// The table read at normalised x with linear interpolation between entries, clamped.
glm::vec4 lookupTransferTable(std::span<const glm::vec4> table, float x);

// Opacity of a step of length d for an opacity a reached over unit_distance:
// 1 - (1 - a)^(d / unit_distance); `exponent` is d / unit_distance.
float correctOpacity(float alpha, float exponent);

}  // namespace facetray::scene
