// The three degrees of interest of a view (doi_c, doi_d, doi_s), in C++ and on the device.
#include <random>

#include <gtest/gtest.h>

#include "doi/two_features.h"

#include "doi/view_doi.h"

namespace facetray::doi {
namespace {

using fixtures::twoFeatures;

TEST(ViewDoi, CriterionFeatureAndSet) {
    const FeatureSet set = twoFeatures();
    const std::vector<float> a = {0.5f, 3.0f, 5.5f, 0.5f};
    const std::vector<float> b = {15.0f, 15.0f, 15.0f, 7.5f};
    const std::vector<std::vector<float>> columns = {a, b, a};
    const ViewDoi doi = evaluateViewDoi(set, columns, ViewCriterion{0, {1}});
    // Item 0 is in the feature; item 1 only in this view's brush; item 2 in the view's brush and
    // in the other feature; item 3 half in the brush and so half in the feature.
    EXPECT_EQ(doi.criterion, (std::vector<float>{1.0f, 1.0f, 1.0f, 0.5f}));
    EXPECT_EQ(doi.feature, (std::vector<float>{1.0f, 0.0f, 0.0f, 0.5f}));
    EXPECT_EQ(doi.set, (std::vector<float>{1.0f, 0.0f, 1.0f, 0.5f}));
    EXPECT_EQ(doi.set, evaluateDoi(set, columns));
    // A view owning the whole first feature: doi_c = doi_d.
    EXPECT_EQ(evaluateViewDoi(set, columns, ViewCriterion{0, {}}).criterion, doi.feature);
    // A view without criteria shows the set as its feature.
    const ViewDoi plain = evaluateViewDoi(set, columns, std::nullopt);
    EXPECT_EQ(plain.criterion, doi.set);
    EXPECT_EQ(plain.feature, doi.set);
}

TEST(ViewDoi, OrderingHoldsForEveryNorm) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> value(-2.0f, 32.0f);
    FeatureSet set = twoFeatures();
    std::vector<std::vector<float>> columns(3, std::vector<float>(500));
    for (auto& c : columns)
        for (float& v : c) v = value(rng);
    for (AndNorm andNorm : {AndNorm::Minimum, AndNorm::Product})
        for (OrNorm orNorm : {OrNorm::Maximum, OrNorm::ProbabilisticSum}) {
            set.andNorm = andNorm;
            set.orNorm = orNorm;
            const ViewDoi doi = evaluateViewDoi(set, columns, ViewCriterion{0, {0}});
            for (size_t i = 0; i < 500; ++i) {
                EXPECT_LE(doi.feature[i], doi.criterion[i]);
                EXPECT_LE(doi.feature[i], doi.set[i]);
            }
        }
}

TEST(ViewDoi, UnknownViewCriteriaAreErrors) {
    const FeatureSet set = twoFeatures();
    const std::vector<std::vector<float>> columns = {{1.0f}, {1.0f}, {1.0f}};
    EXPECT_THROW(evaluateViewDoi(set, columns, ViewCriterion{2, {}}), std::invalid_argument);
    EXPECT_THROW(evaluateViewDoi(set, columns, ViewCriterion{1, {1}}), std::invalid_argument);
}

}  // namespace
}  // namespace facetray::doi
