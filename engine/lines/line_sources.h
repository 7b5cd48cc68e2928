// The three line views as groups of segments in plot space [0, 1]^2 (x to the right, y up):
// parallel coordinates (one group per pair of neighbouring axes, one segment per row), time
// series (one group per pair of consecutive time steps, one segment per item) and phase-space
// diagrams (the same, with two attributes as x and y). A group is what one binmap covers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lines/table.h"

namespace facetray::lines {

// One coordinate of one end of a group's segments: a column window normalised by its range,
// or a constant (an axis position, a point in time).
struct PlotCoordinate {
    const float* values = nullptr;  // one value per item; null: `constant`
    float constant = 0.0f;
    float lo = 0.0f;
    float scale = 1.0f;  // 1 / (hi - lo)
    bool varies() const { return values != nullptr; }
    float at(size_t item) const { return values ? (values[item] - lo) * scale : constant; }
};

// The three degrees of interest of one item in one view (doi/view_doi.h): its criterion,
// feature and feature set. One value stands for all three (a view with a single selection).
struct DoiTriple {
    float criterion = 0.0f, feature = 0.0f, set = 0.0f;  // doi_c, doi_d, doi_s
    DoiTriple() = default;
    DoiTriple(float all) : criterion(all), feature(all), set(all) {}
    DoiTriple(float c, float d, float s) : criterion(c), feature(d), set(s) {}
    DoiTriple& operator+=(const DoiTriple& o) {
        criterion += o.criterion, feature += o.feature, set += o.set;
        return *this;
    }
    DoiTriple operator*(float k) const { return {criterion * k, feature * k, set * k}; }
};

struct SegmentGroup {
    PlotCoordinate x0, y0, x1, y1;
    const DoiTriple* doi0 = nullptr;  // degrees of interest at each end, per item; null: none
    const DoiTriple* doi1 = nullptr;
    size_t items = 0;
};

// Scatterplots and histograms are drawn by point_views.h, not as segment groups.
enum class ViewKind { ParallelCoordinates, TimeSeries, PhaseSpace, Scatterplot, Histogram };

struct LineView {
    ViewKind kind = ViewKind::ParallelCoordinates;
    // Parallel coordinates: the axes in order; time series: one attribute; phase space: x, y.
    std::vector<std::string> axes;
    // Per axis: the value range mapped onto [0, 1]; absent: the column's finite range.
    std::vector<std::optional<std::pair<float, float>>> ranges;
};

// The segment groups of `view` over `table`; `doi` (one triple per row, or empty) gives the
// focus. The groups point into `table` and `doi`, which must outlive them. Errors name the
// table's source and the axis.
std::vector<SegmentGroup> segmentGroups(const Table& table, const LineView& view, const std::vector<DoiTriple>& doi);

// Axis `axis` of the view over all rows: its column normalised by its range (the view's, or
// the column's finite range). Errors name the table's source and the axis.
PlotCoordinate axisCoordinate(const Table& table, const LineView& view, size_t axis);

// The range a column covers (finite values only); [0, 1] for a column without any.
std::pair<float, float> finiteColumnRange(const std::vector<float>& column);

// A degree of interest of 1 for rows whose `column` lies in [lo, hi] and 0 elsewhere: the
// simplest focus, a single selection (all three levels equal).
std::vector<DoiTriple> columnRangeDoi(const Table& table, const std::string& column, float lo, float hi);

}  // namespace facetray::lines
