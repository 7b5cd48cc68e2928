#include "lines/point_views.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace facetray::lines {

namespace {

void checkAxes(const Table& table, const LineView& view, size_t axes, const char* what) {
    if (view.axes.size() != axes) throw std::runtime_error(table.source + ": " + what);
}

void checkDoi(const Table& table, const std::vector<DoiTriple>& doi) {
    if (!doi.empty() && doi.size() != table.rows)
        throw std::runtime_error(table.source + ": the degree of interest has " + std::to_string(doi.size()) + " values for " +
                                 std::to_string(table.rows) + " rows");
}

// The plot area of the frame: pixel columns [x0, x0 + w), rows [y0, y0 + h), y up in the plot.
struct PlotArea {
    int x0, y0, w, h;
};
PlotArea plotArea(const PlotFrame& frame) {
    const int m = int(frame.margin);
    return {m, m, std::max(1, int(frame.width) - 2 * m), std::max(1, int(frame.height) - 2 * m)};
}

void add(FloatImage& image, int x, int y, const DoiTriple& doi, float count) {
    float* p = image.at(uint32_t(x), uint32_t(y));
    p[0] += count * doi.criterion;
    p[1] += count * doi.feature;
    p[2] += count * doi.set;
    p[3] += count;
}

}  // namespace

FloatImage scatterplotImage(const Table& table, const LineView& view, const std::vector<DoiTriple>& doi, const PlotFrame& frame) {
    checkAxes(table, view, 2, "a scatterplot needs exactly two attributes (x, y)");
    checkDoi(table, doi);
    const PlotCoordinate x = axisCoordinate(table, view, 0), y = axisCoordinate(table, view, 1);
    const PlotArea area = plotArea(frame);
    FloatImage image(frame.width, frame.height, 4);
    for (size_t r = 0; r < table.rows; ++r) {
        const float u = x.at(r), v = y.at(r);
        if (!(std::isfinite(u) && std::isfinite(v))) continue;
        // Values outside the range clamp to the border pixels, as binning clamps to its bins.
        const int px = area.x0 + std::min(area.w - 1, int(std::clamp(u, 0.0f, 1.0f) * float(area.w)));
        const int py = area.y0 + area.h - 1 - std::min(area.h - 1, int(std::clamp(v, 0.0f, 1.0f) * float(area.h)));
        add(image, px, py, doi.empty() ? DoiTriple() : doi[r], 1.0f);
    }
    return image;
}

FloatImage histogramImage(const Table& table, const LineView& view, const std::vector<DoiTriple>& doi, uint32_t bins,
                          const PlotFrame& frame) {
    checkAxes(table, view, 1, "a histogram needs exactly one attribute");
    checkDoi(table, doi);
    if (bins == 0) throw std::invalid_argument("histogramImage: bins must be positive");
    const PlotCoordinate x = axisCoordinate(table, view, 0);
    // Per bin: the count and the summed weights of the three levels (eq. 3.1 per item).
    struct Bin {
        double count = 0, feature = 0, set = 0, criterion = 0;
    };
    std::vector<Bin> histogram(bins);
    for (size_t r = 0; r < table.rows; ++r) {
        const float u = x.at(r);
        if (!std::isfinite(u)) continue;
        Bin& b = histogram[std::min(bins - 1, uint32_t(std::clamp(u, 0.0f, 1.0f) * float(bins)))];
        b.count += 1.0;
        if (doi.empty()) continue;
        const DoiTriple& d = doi[r];
        b.feature += d.feature;
        b.set += std::max(d.set - d.feature, 0.0f);
        b.criterion += std::max(d.criterion - d.set, 0.0f);
    }
    double fullest = 0.0;
    for (const Bin& b : histogram) fullest = std::max(fullest, b.count);
    const PlotArea area = plotArea(frame);
    FloatImage image(frame.width, frame.height, 4);
    if (fullest == 0.0) return image;
    for (int px = 0; px < area.w; ++px) {
        const Bin& b = histogram[std::min<size_t>(bins - 1, size_t(px) * bins / size_t(area.w))];
        const int height = int(std::lround(b.count / fullest * area.h));
        for (int k = 0; k < height; ++k) {
            // The share of the bar below this pixel's centre picks its level.
            const double share = (double(k) + 0.5) / double(height) * b.count;
            const DoiTriple level = share < b.feature                       ? DoiTriple(1.0f)
                                    : share < b.feature + b.set              ? DoiTriple(0.0f, 0.0f, 1.0f)
                                    : share < b.feature + b.set + b.criterion ? DoiTriple(1.0f, 0.0f, 0.0f)
                                                                              : DoiTriple(0.0f);
            add(image, area.x0 + px, area.y0 + area.h - 1 - k, level, 1.0f);
        }
    }
    return image;
}

}  // namespace facetray::lines
