// The DOI pass against evaluateDoi: random data through trees of every norm, on lavapipe.
#include <random>

#include <gtest/gtest.h>

#include "support/gpu_test.h"
#include "volume/doi_evaluation_pass.h"

namespace facetray::volume {
namespace {

class DoiPassTest : public testing::GpuTest {};

TEST_F(DoiPassTest, MatchesTheReferenceForEveryNorm) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> value(-1.0f, 11.0f);
    doi::FeatureSet set;
    set.features.push_back({{{"a", "", {2.0f, 4.0f, 1.0f, 6.0f, false}}, {"b", "", {0.0f, 5.0f, -1.0f, 8.0f, false}}}});
    set.features.push_back({{{"a", "", {7.0f, 8.0f, 7.0f, 8.0f, false}}}});
    set.features.push_back({{{"c", "", {3.0f, 3.5f, 2.0f, 9.0f, true}}, {"a", "", {0.0f, 9.0f, -1.0f, 10.0f, false}},
                             {"b", "", {1.0f, 2.0f, 0.0f, 10.0f, false}}}});
    const size_t items = 1000;  // not a multiple of the work group
    std::vector<std::vector<float>> columns(set.criterionCount(), std::vector<float>(items));
    for (auto& column : columns)
        for (float& v : column) v = value(rng);
    columns[0][17] = std::numeric_limits<float>::quiet_NaN();
    for (doi::AndNorm andNorm : {doi::AndNorm::Minimum, doi::AndNorm::Product})
        for (doi::OrNorm orNorm : {doi::OrNorm::Maximum, doi::OrNorm::ProbabilisticSum}) {
            set.andNorm = andNorm;
            set.orNorm = orNorm;
            const std::vector<float> expected = doi::evaluateDoi(set, columns);
            const std::vector<float> gpu = evaluateDoiOnDevice(context(), set, columns);
            ASSERT_EQ(gpu.size(), expected.size());
            double worst = 0.0, mean = 0.0;
            for (size_t i = 0; i < items; ++i) {
                worst = std::max(worst, double(std::abs(gpu[i] - expected[i])));
                mean += expected[i];
            }
            EXPECT_LT(worst, 1e-6) << int(andNorm) << " " << int(orNorm);
            EXPECT_GT(mean / items, 0.05) << "the trees must select something";
            EXPECT_LT(mean / items, 0.95) << "and not everything";

            // A view owning two criteria of the third feature, and a view without criteria.
            for (const std::optional<doi::ViewCriterion>& view :
                 {std::optional<doi::ViewCriterion>(doi::ViewCriterion{2, {0, 2}}), std::optional<doi::ViewCriterion>()}) {
                const doi::ViewDoi want = doi::evaluateViewDoi(set, columns, view);
                const doi::ViewDoi got = evaluateViewDoiOnDevice(context(), set, columns, view);
                ASSERT_EQ(got.criterion.size(), items);
                ASSERT_EQ(got.feature.size(), items);
                ASSERT_EQ(got.set.size(), items);
                double worstView = 0.0, criterionAboveFeature = 0.0;
                for (size_t i = 0; i < items; ++i) {
                    worstView = std::max({worstView, double(std::abs(got.criterion[i] - want.criterion[i])),
                                          double(std::abs(got.feature[i] - want.feature[i])),
                                          double(std::abs(got.set[i] - want.set[i]))});
                    criterionAboveFeature += want.criterion[i] - want.feature[i];
                }
                EXPECT_LT(worstView, 1e-6) << int(andNorm) << " " << int(orNorm);
                if (view) {
                    EXPECT_GT(criterionAboveFeature / items, 0.01) << "the view's criterion must differ from its feature";
                }
            }
        }
}

}  // namespace
}  // namespace facetray::volume
