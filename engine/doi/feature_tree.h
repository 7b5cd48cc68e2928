// The feature definition tree (thesis §3.2, §3.3.2): criteria are smooth range brushes on a
// field, features combine their criteria with a fuzzy AND, the feature set combines its
// features with a fuzzy OR. The result is a degree of interest (DOI) in [0, 1] per data item
// (a cell or a point). This is the plain C++ reference; the GPU pass
// (engine/volume/doi_evaluation_pass.h, shaders/comp/doi_evaluate.comp) evaluates the same
// encoded tree.
//
// A smooth range brush on value v, with outer interval [ol, oh] around inner [il, ih]:
//   1 on [il, ih], rising linearly from 0 at ol to 1 at il, falling from 1 at ih to 0 at oh,
//   0 outside [ol, oh] (NaN lies outside every interval); a binary brush has outer == inner.
//   An inverted brush gives 1 - that. A criterion may read its field at a fixed time step instead of the
//   rendered one: the timestep brush of §4.2.2.4 (inverted: "zero if the value lies in the
//   interval at that time step, one otherwise").
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "doi/similarity_brush.h"

namespace facetray::doi {

struct RangeBrush {
    float innerLo = 0.0f, innerHi = 0.0f;
    float outerLo = 0.0f, outerHi = 0.0f;  // outerLo <= innerLo <= innerHi <= outerHi
    bool inverted = false;
};

struct Criterion {
    std::string field;  // a scalar field; a vector field's magnitude
    std::string time;   // empty: the rendered time step; otherwise a timestep brush
    RangeBrush brush;
    // A function-similarity brush (similarity_brush.h): the criterion's value is the distance
    // of the item's curve of `field` over all time steps from this target, and `brush`
    // thresholds it.
    std::optional<SimilarityTarget> similarity = std::nullopt;
};

struct Feature {
    std::vector<Criterion> criteria;
};

enum class AndNorm : uint32_t { Minimum = 0, Product = 1 };
enum class OrNorm : uint32_t { Maximum = 0, ProbabilisticSum = 1 };

struct FeatureSet {
    std::vector<Feature> features;
    AndNorm andNorm = AndNorm::Minimum;
    OrNorm orNorm = OrNorm::Maximum;

    bool empty() const { return features.empty(); }
    size_t criterionCount() const;
};

float brushDoi(const RangeBrush& brush, float value);
float fuzzyAnd(AndNorm norm, float a, float b);
float fuzzyOr(OrNorm norm, float a, float b);

// Per item: the DOI of the feature set. columns[k] holds the values of the k-th criterion
// (features in order, criteria in order within each), one per item; all equally long.
// Throws std::invalid_argument for a column count or length that does not fit.
std::vector<float> evaluateDoi(const FeatureSet& set, std::span<const std::vector<float>> columns);

// The item count of columns that fit the set (one column per criterion, all equally long);
// throws std::invalid_argument otherwise. evaluateDoi and the DOI pass check with it.
size_t checkColumns(const FeatureSet& set, std::span<const std::vector<float>> columns);

// Throws std::invalid_argument naming the feature and criterion of a brush whose intervals
// are not nested (outerLo <= innerLo <= innerHi <= outerHi, all finite) or a feature without
// criteria.
void validate(const FeatureSet& set);

}  // namespace facetray::doi
