// The function-similarity brush of thesis §3.3.2.3: every item's curve over time (its values
// at the sample times) is compared with a target curve, linear between control points (t_i,
// y_i); the distance, in the units of the values, passes two thresholds into a smooth DOI.
//
//   comparison  Raw: the values as they are. Gradient: the slopes of curve and target on every
//               sample interval (invariant to a vertical offset). MeanAligned: curve and target
//               each less their mean over the common interval [T1, T2] (the integral of the
//               linear interpolant / (T2 - T1)), invariant to an offset and steadier than
//               gradients under noise.
//   distance    Maximum: the largest |f - g| over the samples in [T1, T2] (gradients: over the
//               intervals). Average: the mean of |f - g| weighted by the sample intervals (half
//               of each neighbouring interval inside [T1, T2]; gradients: the interval lengths),
//               so unequal sampling does not weigh dense stretches more.
//   DOI         1 up to `inner`, falling linearly to 0 at `outer` (binary where they are equal);
//               thresholds in the units of the values (gradients: values per unit of time).
//
// [T1, T2] is where the target and the sample times overlap. Curves with a NaN sample in it,
// or fewer than two samples in it, have no distance (NaN) and DOI 0. Items are evaluated on
// all hardware threads. In the feature tree (feature_tree.h) a criterion with a similarity
// target reads these distances as its values, and its range brush [0, inner] in [0, outer]
// gives the DOI.
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace facetray::doi {

enum class Comparison { Raw, Gradient, MeanAligned };
enum class DistanceAggregation { Maximum, Average };

struct SimilarityTarget {
    std::vector<std::pair<float, float>> points;  // (t, y), t strictly increasing, at least two
    Comparison comparison = Comparison::Raw;
    DistanceAggregation distance = DistanceAggregation::Average;
};

// Throws std::invalid_argument for a target of fewer than two points or whose times do not
// increase.
void validate(const SimilarityTarget& target);

// The distance of one curve (values at `times`) from the target; NaN where it has none.
float similarityDistance(const SimilarityTarget& target, std::span<const float> times, std::span<const float> values);

// Per item the distance of its curve in a column laid out step-major (item i at step s is
// column[s * items + i], as line-plot tables store it), times.size() steps, increasing.
std::vector<float> similarityDistances(const SimilarityTarget& target, std::span<const float> times,
                                       std::span<const float> column, size_t items);

// Per item the DOI: 1 up to distance `inner`, 0 from `outer` (0 <= inner <= outer).
std::vector<float> similarityDoi(const SimilarityTarget& target, float inner, float outer, std::span<const float> times,
                                 std::span<const float> column, size_t items);

}  // namespace facetray::doi
