#include "doi/similarity_brush.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "doi/feature_tree.h"
#include "mesh/parallel_for.h"

namespace facetray::doi {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The target's value at t, linear between its control points (t inside their range).
float targetAt(const SimilarityTarget& target, float t) {
    const auto& p = target.points;
    size_t k = 1;
    while (k + 1 < p.size() && p[k].first < t) ++k;
    const float u = (t - p[k - 1].first) / (p[k].first - p[k - 1].first);
    return p[k - 1].second + u * (p[k].second - p[k - 1].second);
}

// The mean over [ts.front(), ts.back()] of the linear interpolant of (ts, ys).
double meanOf(std::span<const float> ts, std::span<const double> ys) {
    double area = 0.0;
    for (size_t i = 0; i + 1 < ts.size(); ++i) area += 0.5 * (ys[i] + ys[i + 1]) * (ts[i + 1] - ts[i]);
    return area / (ts.back() - ts.front());
}

}  // namespace

void validate(const SimilarityTarget& target) {
    const auto& p = target.points;
    if (p.size() < 2) throw std::invalid_argument("a similarity target needs at least two control points");
    for (size_t i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p[i].first) || !std::isfinite(p[i].second))
            throw std::invalid_argument("similarity control point " + std::to_string(i) + " is not finite");
        if (i > 0 && !(p[i].first > p[i - 1].first))
            throw std::invalid_argument("similarity control point " + std::to_string(i) + " does not lie after the one before");
    }
}

float similarityDistance(const SimilarityTarget& target, std::span<const float> times, std::span<const float> values) {
    const float T1 = std::max(target.points.front().first, times.front());
    const float T2 = std::min(target.points.back().first, times.back());
    // The samples inside the common interval.
    size_t first = 0, last = times.size();
    while (first < times.size() && times[first] < T1) ++first;
    while (last > first && times[last - 1] > T2) --last;
    if (last - first < 2) return kNaN;
    const std::span<const float> ts = times.subspan(first, last - first);
    std::vector<double> f(ts.size()), g(ts.size());
    for (size_t i = 0; i < ts.size(); ++i) {
        f[i] = values[first + i];
        if (!std::isfinite(f[i])) return kNaN;
        g[i] = targetAt(target, ts[i]);
    }
    if (target.comparison == Comparison::MeanAligned) {
        const double mf = meanOf(ts, f), mg = meanOf(ts, g);
        for (size_t i = 0; i < ts.size(); ++i) f[i] -= mf, g[i] -= mg;
    }
    // Differences with their weights: per sample, or per interval for gradients.
    double worst = 0.0, sum = 0.0, weights = 0.0;
    auto add = [&](double d, double w) {
        worst = std::max(worst, d);
        sum += d * w;
        weights += w;
    };
    if (target.comparison == Comparison::Gradient) {
        for (size_t i = 0; i + 1 < ts.size(); ++i) {
            const double dt = ts[i + 1] - ts[i];
            add(std::abs((f[i + 1] - f[i]) - (g[i + 1] - g[i])) / dt, dt);
        }
    } else {
        for (size_t i = 0; i < ts.size(); ++i) {
            const double before = i > 0 ? ts[i] - ts[i - 1] : 0.0, after = i + 1 < ts.size() ? ts[i + 1] - ts[i] : 0.0;
            add(std::abs(f[i] - g[i]), 0.5 * (before + after));
        }
    }
    return float(target.distance == DistanceAggregation::Maximum ? worst : sum / weights);
}

std::vector<float> similarityDistances(const SimilarityTarget& target, std::span<const float> times,
                                       std::span<const float> column, size_t items) {
    validate(target);
    if (column.size() != times.size() * items)
        throw std::invalid_argument("a similarity brush over " + std::to_string(times.size()) + " time steps of " +
                                    std::to_string(items) + " items needs " + std::to_string(times.size() * items) +
                                    " values, not " + std::to_string(column.size()));
    for (size_t s = 1; s < times.size(); ++s)
        if (!(times[s] > times[s - 1])) throw std::invalid_argument("similarity sample times must increase");
    std::vector<float> distances(items);
    mesh::parallelFor(
        items,
        [&](size_t begin, size_t end, size_t) {
            std::vector<float> curve(times.size());
            for (size_t i = begin; i < end; ++i) {
                for (size_t s = 0; s < times.size(); ++s) curve[s] = column[s * items + i];
                distances[i] = similarityDistance(target, times, curve);
            }
        },
        4096);
    return distances;
}

std::vector<float> similarityDoi(const SimilarityTarget& target, float inner, float outer, std::span<const float> times,
                                 std::span<const float> column, size_t items) {
    if (!(inner >= 0.0f && inner <= outer && std::isfinite(outer)))
        throw std::invalid_argument("similarity thresholds must satisfy 0 <= inner <= outer");
    const RangeBrush threshold{0.0f, inner, 0.0f, outer, false};
    std::vector<float> doi = similarityDistances(target, times, column, items);
    for (float& d : doi) d = brushDoi(threshold, d);  // NaN lies outside the brush: 0
    return doi;
}

}  // namespace facetray::doi
