// The feature tree the DOI tests share: two features over two fields,
// (a in [0, 1] AND b smoothly in [10, 20]) OR (a smoothly in [5, 6]).
#pragma once

#include "doi/feature_tree.h"

namespace facetray::doi::fixtures {

inline FeatureSet twoFeatures() {
    FeatureSet set;
    set.features.push_back({{{"a", "", {0.0f, 1.0f, 0.0f, 1.0f, false}}, {"b", "", {10.0f, 20.0f, 5.0f, 30.0f, false}}}});
    set.features.push_back({{{"a", "", {5.0f, 6.0f, 4.0f, 6.0f, false}}}});
    return set;
}

}  // namespace facetray::doi::fixtures
