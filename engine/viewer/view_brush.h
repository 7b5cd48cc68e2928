// Brushing in the attribute views (thesis §3.2): a mouse drag in a view becomes a range brush
// on the scene's feature tree, so that every view (the volume's DOI included) shows it. The
// plot frame is the views' (lines::PlotFrame): render.size with `margin` pixels on each side,
// plot y up. A brushed axis needs its range in the scene (axes [{"column", "range"}]).
//
// What a drag brushes, per view:
// - parallel coordinates: a vertical drag along an axis (within 12 pixels) brushes that axis;
// - scatterplot and phase space: a rectangle brushes both attributes (two criteria, their AND);
//   in a phase space every item's point at every time step is tested, so the lines through the
//   rectangle are in focus, and the volume view shows the cells inside it at its time step;
// - histogram: a horizontal drag brushes its attribute;
// - time series: a rectangle brushes the attribute's value range (its y extent) at each time
//   step its x extent covers, as one timestep brush per step (Criterion::time, §4.2.2.4): the
//   curves that stay inside the rectangle over its time span. A rectangle between two steps
//   brushes the nearest one when it lies within 12 pixels of it; a vertical drag therefore
//   brushes one step, the "vertical interval selections at different positions" of §3.3.2.3.
//
// Smooth brushing (§3.2, [32]): a plain drag sets a binary brush (outer = inner); a drag with
// BrushInterval::Outer (Ctrl in the viewer) sets the outer interval of the view's existing
// brushes it covers to the drag's interval joined with their inner one, so that the DOI falls
// linearly from 1 at the inner interval to 0 at the outer one. A drag within the inner interval
// makes the brush binary again.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace facetray::viewer {

struct AppliedBrush {
    std::string description;  // "views[1]: pressure in [0.2, 0.4] (feature 0)", for the log
};

enum class BrushInterval { Inner, Outer };

// A drag from `from` to `to` in view `view`'s own pixels (y downwards). Inner: the brush
// replaces the view's criterion on the same attribute (and time step), or joins the view's
// criteria (a view without any gets a new feature of the tree). Outer: widens the view's
// existing criteria only. `timeSteps` names the data's time steps, the x axis of a time series.
// Returns nothing where the drag brushes nothing (not along an axis, an empty interval, no
// brush to widen); throws std::runtime_error naming the view and axis where the axis has no
// range, or where a time series is brushed without time steps.
std::optional<AppliedBrush> applyViewBrush(scene::Scene& scene, size_t view, glm::vec2 from, glm::vec2 to,
                                           BrushInterval interval = BrushInterval::Inner,
                                           const std::vector<std::string>& timeSteps = {});

// A click at `at` (view pixels) removes the view's criteria on the attribute under it: the
// axis within 12 pixels (parallel coordinates) or the view's attributes (every other view;
// a time series loses its brushes at every time step). A feature left without criteria leaves
// the tree, and every view's criterion is renumbered, so the tree stays valid. Returns nothing
// where the view owns no criterion there.
std::optional<AppliedBrush> removeViewBrush(scene::Scene& scene, size_t view, glm::vec2 at);

}  // namespace facetray::viewer
