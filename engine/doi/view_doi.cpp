#include "doi/view_doi.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace facetray::doi {

void validateView(const FeatureSet& set, const ViewCriterion& view) {
    if (view.feature >= set.features.size())
        throw std::invalid_argument("the view's feature " + std::to_string(view.feature) + " is not in the feature set (" +
                                    std::to_string(set.features.size()) + " features)");
    for (uint32_t c : view.criteria)
        if (c >= set.features[view.feature].criteria.size())
            throw std::invalid_argument("the view's criterion " + std::to_string(c) + " is not in feature " +
                                        std::to_string(view.feature));
}

bool ownsCriterion(const std::optional<ViewCriterion>& view, uint32_t feature, uint32_t criterion) {
    if (!view || view->feature != feature) return false;
    return view->criteria.empty() ||
           std::find(view->criteria.begin(), view->criteria.end(), criterion) != view->criteria.end();
}

ViewDoi evaluateViewDoi(const FeatureSet& set, std::span<const std::vector<float>> columns,
                        const std::optional<ViewCriterion>& view) {
    const size_t items = checkColumns(set, columns);
    if (view) validateView(set, *view);
    ViewDoi out{std::vector<float>(items), std::vector<float>(items), std::vector<float>(items)};
    for (size_t i = 0; i < items; ++i) {
        float setDoi = 0.0f, viewFeature = 0.0f, viewCriterion = 1.0f;  // the norms' identities
        size_t k = 0;
        for (uint32_t f = 0; f < set.features.size(); ++f) {
            float featureDoi = 1.0f;
            for (uint32_t c = 0; c < set.features[f].criteria.size(); ++c) {
                const float doi = brushDoi(set.features[f].criteria[c].brush, columns[k++][i]);
                featureDoi = fuzzyAnd(set.andNorm, featureDoi, doi);
                if (ownsCriterion(view, f, c)) viewCriterion = fuzzyAnd(set.andNorm, viewCriterion, doi);
            }
            setDoi = fuzzyOr(set.orNorm, setDoi, featureDoi);
            if (view && view->feature == f) viewFeature = featureDoi;
        }
        out.set[i] = setDoi;
        out.feature[i] = view ? viewFeature : setDoi;
        out.criterion[i] = view ? viewCriterion : setDoi;
    }
    return out;
}

}  // namespace facetray::doi
