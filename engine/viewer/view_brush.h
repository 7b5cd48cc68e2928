// Brushing in the attribute views (thesis §3.2): a mouse drag in a view becomes a range brush
// on the scene's feature tree, so that every view (the volume's DOI included) shows it. The
// plot frame is the views' (lines::PlotFrame): render.size with `margin` pixels on each side,
// plot y up. On parallel coordinates a vertical drag along an axis brushes that axis; in a
// scatterplot a rectangle brushes both attributes; in a histogram a horizontal drag brushes
// its attribute. A brushed axis needs its range in the scene (axes [{"column", "range"}]).
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace facetray::viewer {

struct AppliedBrush {
    std::string description;  // "views[1]: pressure in [0.2, 0.4] (feature 0)", for the log
};

// A drag from `from` to `to` in view `view`'s own pixels (y downwards). The brush is binary
// (outer = inner). It replaces the view's criterion on the same attribute, or joins the
// view's criteria (a view without any gets a new feature of the tree). Returns nothing where
// the drag brushes nothing (not along an axis, an empty interval); throws std::runtime_error
// naming the view and axis where the axis has no range.
std::optional<AppliedBrush> applyViewBrush(scene::Scene& scene, size_t view, glm::vec2 from, glm::vec2 to);

}  // namespace facetray::viewer
