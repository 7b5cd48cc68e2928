// The three degrees of interest a view shows per item (thesis §3.3.2): doi_c, the view's own
// criterion; doi_d, the feature that criterion belongs to (a fuzzy AND of its criteria); doi_s,
// the whole feature set (a fuzzy OR of the features). All three come from one feature tree,
// so doi_d <= doi_c and doi_d <= doi_s hold for every item.
//
// A view owns some criteria of one feature (the brushes drawn in it); its doi_c is their fuzzy
// AND. A view that owns no criteria shows the feature set as its feature: c = d = s.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "doi/feature_tree.h"

namespace facetray::doi {

struct ViewCriterion {
    uint32_t feature = 0;
    std::vector<uint32_t> criteria;  // indices within the feature; empty: all of them
};

struct ViewDoi {
    std::vector<float> criterion, feature, set;  // doi_c, doi_d, doi_s per item
};

// Whether criterion `criterion` of feature `feature` belongs to the view's criterion.
bool ownsCriterion(const std::optional<ViewCriterion>& view, uint32_t feature, uint32_t criterion);

// doi_c, doi_d, doi_s per item; columns as evaluateDoi takes them. Throws
// std::invalid_argument for columns that do not fit and for a view criterion the set lacks.
ViewDoi evaluateViewDoi(const FeatureSet& set, std::span<const std::vector<float>> columns,
                        const std::optional<ViewCriterion>& view);

// Throws std::invalid_argument naming the feature or criterion index the set does not have.
void validateView(const FeatureSet& set, const ViewCriterion& view);

}  // namespace facetray::doi
