#include "lines/line_sources.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace facetray::lines {

std::pair<float, float> finiteColumnRange(const std::vector<float>& column) {
    float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
    for (float v : column)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    return lo <= hi ? std::pair(lo, hi) : std::pair(0.0f, 1.0f);
}

std::vector<DoiTriple> columnRangeDoi(const Table& table, const std::string& column, float lo, float hi) {
    const std::vector<float>& values = table.column(column);
    std::vector<DoiTriple> doi(values.size());
    for (size_t i = 0; i < values.size(); ++i) doi[i] = values[i] >= lo && values[i] <= hi ? 1.0f : 0.0f;
    return doi;
}

namespace {

struct AxisWindow {
    const std::vector<float>* column;
    float lo, scale;
    PlotCoordinate at(size_t firstRow) const { return {column->data() + firstRow, 0.0f, lo, scale}; }
};

AxisWindow axisWindow(const Table& table, const LineView& view, size_t axis) {
    const std::vector<float>& column = table.column(view.axes[axis]);
    auto [lo, hi] = axis < view.ranges.size() && view.ranges[axis] ? *view.ranges[axis] : finiteColumnRange(column);
    if (!(hi > lo)) {
        if (axis < view.ranges.size() && view.ranges[axis])
            throw std::runtime_error(table.source + ": the range of axis '" + view.axes[axis] + "' is empty");
        hi = lo + 1.0f;  // a constant column draws at the bottom of its axis
    }
    return {&column, lo, 1.0f / (hi - lo)};
}

PlotCoordinate constant(float value) { return {nullptr, value, 0.0f, 1.0f}; }

}  // namespace

PlotCoordinate axisCoordinate(const Table& table, const LineView& view, size_t axis) { return axisWindow(table, view, axis).at(0); }

std::vector<SegmentGroup> segmentGroups(const Table& table, const LineView& view, const std::vector<DoiTriple>& doi) {
    if (!doi.empty() && doi.size() != table.rows)
        throw std::runtime_error(table.source + ": the degree of interest has " + std::to_string(doi.size()) +
                                 " values for " + std::to_string(table.rows) + " rows");
    if (view.kind == ViewKind::Scatterplot || view.kind == ViewKind::Histogram)
        throw std::invalid_argument("segmentGroups: scatterplots and histograms have no segments");
    const size_t needed = view.kind == ViewKind::ParallelCoordinates ? 2 : view.kind == ViewKind::TimeSeries ? 1 : 2;
    if (view.axes.size() < needed || (view.kind != ViewKind::ParallelCoordinates && view.axes.size() != needed))
        throw std::runtime_error(table.source + ": " +
                                 (view.kind == ViewKind::ParallelCoordinates ? "parallel coordinates need at least two axes"
                                  : view.kind == ViewKind::TimeSeries        ? "a time series needs exactly one attribute"
                                                                             : "a phase-space diagram needs exactly two attributes (x, y)"));
    const DoiTriple* doiRows = doi.empty() ? nullptr : doi.data();
    std::vector<SegmentGroup> groups;
    if (view.kind == ViewKind::ParallelCoordinates) {
        const size_t axes = view.axes.size();
        std::vector<AxisWindow> windows;
        for (size_t a = 0; a < axes; ++a) windows.push_back(axisWindow(table, view, a));
        for (size_t a = 0; a + 1 < axes; ++a)
            groups.push_back({constant(float(a) / float(axes - 1)), windows[a].at(0), constant(float(a + 1) / float(axes - 1)),
                              windows[a + 1].at(0), doiRows, doiRows, table.rows});
        return groups;
    }
    if (table.steps < 2)
        throw std::runtime_error(table.source + ": time series and phase-space diagrams need data with at least two time steps");
    const size_t items = table.items;
    auto doiAt = [&](size_t step) { return doiRows ? doiRows + step * items : nullptr; };
    const AxisWindow first = axisWindow(table, view, 0);
    for (size_t step = 0; step + 1 < table.steps; ++step) {
        const size_t a = step * items, b = (step + 1) * items;
        if (view.kind == ViewKind::TimeSeries) {
            groups.push_back({constant(float(step) / float(table.steps - 1)), first.at(a),
                              constant(float(step + 1) / float(table.steps - 1)), first.at(b), doiAt(step), doiAt(step + 1), items});
        } else {
            const AxisWindow second = axisWindow(table, view, 1);
            groups.push_back({first.at(a), second.at(a), first.at(b), second.at(b), doiAt(step), doiAt(step + 1), items});
        }
    }
    return groups;
}

}  // namespace facetray::lines
