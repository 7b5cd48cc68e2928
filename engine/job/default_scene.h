// The scene `facetray render` uses when it is given none: a generated general-polyhedral
// mesh (non-convex agglomerated cells, non-planar faces) with a smooth temperature field.
#pragma once

#include "scene/scene.h"

namespace facetray::job {

scene::Scene defaultScene();

}  // namespace facetray::job
