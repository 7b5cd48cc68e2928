// The "lines" section of a scene file: a line plot of a table or of a data set's time steps
// (parallel coordinates, time series, phase space) with coherent noise (thesis §3.4). The
// keys are documented in docs/scene-format.md and docs/lines.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "doi/view_doi.h"

namespace facetray::scene {

class ObjectReader;

// A brush drawn in a view, one interval on one of its axes (a scatterplot's rectangle is two,
// one per axis): a criterion of feature `feature` of the scene's tree, owned by the view.
struct ViewBrush {
    uint32_t feature = 0;
    std::string field;
    doi::RangeBrush brush;
};

// The binned time series of thesis §3.3.2.2 (lines/binned_time_series.h) instead of coherent noise.
struct BinnedSeriesSpec {
    float scale = 1.0f, offset = 0.0f, gamma = 0.7f;
    float ws = 0.7f, wc = 1.0f, wl = 0.7f;
    uint32_t licSteps = 10;
};

struct LinePlotSpec {
    std::string view = "parallel_coordinates";  // or "time_series", "phase_space", "scatterplot", "histogram"
    std::vector<std::string> axes;
    std::vector<std::optional<std::pair<float, float>>> ranges;  // per axis; absent: the column's range
    uint32_t bins = 256;
    // A mesh's rows at the scene's time step only (data.time), as the volume view shows it;
    // otherwise at every time step.
    bool renderedStepOnly = false;
    bool exact = false;                // draw every segment instead of one per bin
    std::string density = "log";       // "linear", "log" or "colour" (the transfer function's colours)
    float margin = 16.0f;              // pixels around the plot
    // The focus: the scene's feature tree (its `doi` section) with the criteria this view owns
    // (none: the feature set is shown as the view's feature); or, in a scene without one, rows
    // whose `focusColumn` lies in focusRange (empty column: no focus).
    std::optional<doi::ViewCriterion> viewCriterion;
    std::vector<ViewBrush> brushes;  // added to the scene's tree (addViewBrushes), owned by the view
    std::string focusColumn;
    std::pair<float, float> focusRange{0.0f, 0.0f};
    // How the focus enters the coherent noise (§3.4.3.5): "context" (it does not: the focus only
    // tints the picture), "blend" (eq. 3.15 before diffusion) or "separate" (its own pipeline).
    std::string focusNoise = "context";
    float focusWeight = 1.0f;          // b of the focus; the context's is 1
    uint32_t iterations = 256;
    float dt = 0.45f;
    float contrast = 0.03f;
    uint32_t seed = 1;
    uint32_t levels = 3;               // n of eq. 3.12
    uint32_t d = 5;
    float gamma = 0.85f;               // eq. 3.16
    std::optional<BinnedSeriesSpec> binnedSeries;  // time series only
    // Adds "diffusion_bandwidth", the memory-bandwidth bound of level 1's diffusion, to every frame.
    bool bandwidthProbe = false;
};

LinePlotSpec readLinePlot(ObjectReader section);

// A brush interval: "inner" [lo, hi] where the DOI is 1 and "outer" around it (binary without);
// a SceneError naming the key where they are not nested.
doi::RangeBrush readBrushInterval(ObjectReader& r);

// Adds the view's brushes to the tree as criteria of their feature (a new feature where the
// index is the tree's feature count) and makes them the view's criterion. Throws SceneError
// (naming `origin`) for brushes of different features, brushes beside a view_criterion, or a
// feature index past the end.
void addViewBrushes(LinePlotSpec& view, doi::FeatureSet& tree, const std::string& origin, const std::string& key);

}  // namespace facetray::scene
