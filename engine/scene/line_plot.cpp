#include "scene/line_plot.h"

#include <algorithm>

#include "scene/object_reader.h"
#include "scene/scene.h"

namespace facetray::scene {

namespace {

uint32_t wholeNumber(ObjectReader& section, const char* key, double lo, double hi) {
    const double v = section.number(key);
    if (v != std::floor(v) || v < lo || v > hi)
        section.fail("must be a whole number from " + std::to_string(int64_t(lo)) + " to " + std::to_string(int64_t(hi)), key);
    return uint32_t(v);
}

// A view's brushes: on a named axis (parallel coordinates), on the one axis (histogram, time
// series), or a rectangle of an x and a y interval (scatterplot, phase space).
std::vector<ViewBrush> readBrushes(ObjectReader& section, const LinePlotSpec& spec) {
    std::vector<ViewBrush> brushes;
    for (ObjectReader& b : section.objects("brushes")) {
        const uint32_t feature = b.has("feature") ? wholeNumber(b, "feature", 0, 65535) : 0;
        if (spec.view == "scatterplot" || spec.view == "phase_space") {
            if (!b.has("x") && !b.has("y")) b.fail("must give an 'x' or a 'y' interval (or both: a rectangle)");
            if (spec.axes.size() != 2) b.fail("needs the view's two axes (x, y)");
            for (const char* axis : {"x", "y"}) {
                if (!b.has(axis)) continue;
                ObjectReader interval = b.child(axis);
                brushes.push_back({feature, spec.axes[axis[0] == 'x' ? 0 : 1], readBrushInterval(interval)});
                interval.rejectUnknownKeys();
            }
        } else {
            std::string field = spec.axes[0];
            if (spec.view == "parallel_coordinates") {
                if (!b.has("axis")) b.fail("must name the 'axis' it is drawn on");
                field = b.string("axis");
                if (std::find(spec.axes.begin(), spec.axes.end(), field) == spec.axes.end())
                    b.fail("must be one of the view's axes", "axis");
            }
            brushes.push_back({feature, field, readBrushInterval(b)});
        }
        b.rejectUnknownKeys();
    }
    return brushes;
}

}  // namespace

doi::RangeBrush readBrushInterval(ObjectReader& r) {
    if (!r.has("inner")) r.fail("must give the 'inner' interval [lo, hi] where the DOI is 1");
    const auto inner = r.numbers<2>("inner");
    const auto outer = r.has("outer") ? r.numbers<2>("outer") : inner;
    if (!(outer[0] <= inner[0] && inner[0] <= inner[1] && inner[1] <= outer[1]))
        r.fail("must have outer[0] <= inner[0] <= inner[1] <= outer[1]", r.has("outer") ? "outer" : "inner");
    return {float(inner[0]), float(inner[1]), float(outer[0]), float(outer[1]), false};
}

void addViewBrushes(LinePlotSpec& view, doi::FeatureSet& tree, const std::string& origin, const std::string& key) {
    if (view.brushes.empty()) return;
    auto fail = [&](const std::string& what) { throw SceneError(origin + ": key '" + key + ".brushes' " + what); };
    if (view.viewCriterion) fail("and 'view_criterion' both say which criteria the view owns; keep one");
    const uint32_t feature = view.brushes[0].feature;
    for (const ViewBrush& b : view.brushes)
        if (b.feature != feature) fail("must all belong to one feature (a view owns criteria of one feature)");
    if (feature > tree.features.size()) fail("names feature " + std::to_string(feature) + ", past the tree's end");
    if (feature == tree.features.size()) tree.features.emplace_back();
    doi::ViewCriterion owned{feature, {}};
    for (const ViewBrush& b : view.brushes) {
        owned.criteria.push_back(uint32_t(tree.features[feature].criteria.size()));
        tree.features[feature].criteria.push_back({b.field, "", b.brush});
    }
    view.viewCriterion = std::move(owned);
}

LinePlotSpec readLinePlot(ObjectReader section) {
    LinePlotSpec spec;
    if (section.has("view")) {
        spec.view = section.string("view");
        if (spec.view != "parallel_coordinates" && spec.view != "time_series" && spec.view != "phase_space" &&
            spec.view != "scatterplot" && spec.view != "histogram")
            section.fail("must be \"parallel_coordinates\", \"time_series\", \"phase_space\", \"scatterplot\" or \"histogram\"",
                         "view");
    }
    if (!section.has("axes")) section.fail("must name its 'axes' (columns)");
    const ObjectReader::json& axes = section.get("axes");
    if (!axes.is_array() || axes.empty()) section.fail("must be a non-empty array of column names or {\"column\", \"range\"}", "axes");
    for (const auto& axis : axes) {
        if (axis.is_string()) {
            spec.axes.push_back(axis.get<std::string>());
            spec.ranges.emplace_back();
            continue;
        }
        ObjectReader entry(axis, section.keyPath("axes"), section.origin());
        spec.axes.push_back(entry.string("column"));
        if (entry.has("range")) {
            const auto r = entry.numbers<2>("range");
            if (!(r[1] > r[0])) entry.fail("must be [low, high] with low < high", "range");
            spec.ranges.emplace_back(std::pair(float(r[0]), float(r[1])));
        } else {
            spec.ranges.emplace_back();
        }
        entry.rejectUnknownKeys();
    }
    if (section.has("time_steps")) {
        const std::string steps = section.string("time_steps");
        if (steps != "all" && steps != "rendered") section.fail("must be \"all\" or \"rendered\"", "time_steps");
        spec.renderedStepOnly = steps == "rendered";
    }
    if (section.has("bins")) spec.bins = wholeNumber(section, "bins", 1, 4096);
    if (section.has("exact")) spec.exact = section.boolean("exact");
    if (section.has("bandwidth_probe")) spec.bandwidthProbe = section.boolean("bandwidth_probe");
    if (section.has("density")) {
        spec.density = section.string("density");
        if (spec.density != "linear" && spec.density != "log" && spec.density != "colour")
            section.fail("must be \"linear\", \"log\" or \"colour\"", "density");
    }
    if (section.has("margin")) spec.margin = float(wholeNumber(section, "margin", 0, 1024));
    if (section.has("brushes")) spec.brushes = readBrushes(section, spec);
    if (section.has("view_criterion")) {
        ObjectReader view = section.child("view_criterion");
        doi::ViewCriterion criterion;
        criterion.feature = wholeNumber(view, "feature", 0, 65535);
        if (view.has("criteria")) {
            const ObjectReader::json& list = view.get("criteria");
            if (!list.is_array()) view.fail("must be an array of criterion indices within the feature", "criteria");
            for (const auto& index : list) {
                if (!index.is_number_unsigned()) view.fail("must be an array of criterion indices within the feature", "criteria");
                criterion.criteria.push_back(index.get<uint32_t>());
            }
        }
        view.rejectUnknownKeys();
        spec.viewCriterion = std::move(criterion);
    }
    if (section.has("focus")) {
        ObjectReader focus = section.child("focus");
        // Without a column the focus is the scene's doi tree; the keys below tune its noise.
        if (focus.has("column") || focus.has("range")) {
            spec.focusColumn = focus.string("column");
            const auto r = focus.numbers<2>("range");
            if (!(r[1] >= r[0])) focus.fail("must be [low, high] with low <= high", "range");
            spec.focusRange = {float(r[0]), float(r[1])};
        }
        if (focus.has("noise")) {
            spec.focusNoise = focus.string("noise");
            if (spec.focusNoise != "context" && spec.focusNoise != "blend" && spec.focusNoise != "separate")
                focus.fail("must be \"context\", \"blend\" or \"separate\"", "noise");
        }
        if (focus.has("weight")) {
            spec.focusWeight = float(focus.number("weight"));
            if (!(spec.focusWeight > 0.0f)) focus.fail("must be positive", "weight");
        }
        focus.rejectUnknownKeys();
    }
    if (section.has("diffusion")) {
        ObjectReader diffusion = section.child("diffusion");
        if (diffusion.has("iterations")) spec.iterations = wholeNumber(diffusion, "iterations", 0, 100000);
        if (diffusion.has("dt")) {
            spec.dt = float(diffusion.number("dt"));
            if (!(spec.dt > 0.0f && spec.dt <= 0.5f)) diffusion.fail("must lie in (0, 0.5] (the explicit stability bound)", "dt");
        }
        if (diffusion.has("contrast")) {
            spec.contrast = float(diffusion.number("contrast"));
            if (!(spec.contrast >= 0.0f && 2.0f * spec.contrast * spec.dt < 1.0f))
                diffusion.fail("must be at least 0 and below 1 / (2 dt)", "contrast");
        }
        if (diffusion.has("seed")) spec.seed = wholeNumber(diffusion, "seed", 0, 4294967295.0);
        diffusion.rejectUnknownKeys();
    }
    if (section.has("binned_series")) {
        if (spec.view != "time_series") section.fail("applies to time series only", "binned_series");
        ObjectReader b = section.child("binned_series");
        BinnedSeriesSpec series;
        if (b.has("scale")) series.scale = float(b.number("scale"));
        if (b.has("offset")) series.offset = float(b.number("offset"));
        if (b.has("gamma")) {
            series.gamma = float(b.number("gamma"));
            if (!(series.gamma > 0.0f && series.gamma <= 10.0f)) b.fail("must lie in (0, 10]", "gamma");
        }
        if (b.has("weights")) {
            const auto w = b.numbers<3>("weights");
            for (double v : w)
                if (!(v >= 0.0 && v <= 1.0)) b.fail("must be three weights (w_s, w_c, w_l) in [0, 1]", "weights");
            series.ws = float(w[0]), series.wc = float(w[1]), series.wl = float(w[2]);
        }
        if (b.has("lic_steps")) series.licSteps = wholeNumber(b, "lic_steps", 0, 256);
        b.rejectUnknownKeys();
        spec.binnedSeries = series;
    }
    if (section.has("noise_levels")) spec.levels = wholeNumber(section, "noise_levels", 1, 4);
    if (section.has("d")) spec.d = wholeNumber(section, "d", 0, 12);
    if (section.has("gamma")) {
        spec.gamma = float(section.number("gamma"));
        if (!(spec.gamma >= 0.0f && spec.gamma <= 1.0f)) section.fail("must lie in [0, 1]", "gamma");
    }
    section.rejectUnknownKeys();
    return spec;
}

}  // namespace facetray::scene
