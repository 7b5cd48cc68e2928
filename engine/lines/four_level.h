// The four-level focus+context colouring of thesis §3.3.2.1 (eq. 3.1): a pixel's (or bin's)
// mean doi_c, doi_d and doi_s give alpha_c = max(doi_c - doi_s, 0), alpha_s = doi_s - doi_d and
// alpha_d = doi_d, and the colours of Figure 3.3 are blended d over s over c over the context
// colour. The weights add no colour that only repeats another level (doi_s = doi_d gives no
// green), which plain alpha blending by the DOIs would (Figure 3.5). shaders/include/four_level.glsl
// is the same function.
#pragma once

#include <glm/glm.hpp>

namespace facetray::lines {

struct FourLevelColours {
    glm::vec3 criterion{0.95f, 0.85f, 0.1f};  // yellow: selected in this view only
    glm::vec3 feature{0.9f, 0.15f, 0.1f};     // red: in this view's feature
    glm::vec3 set{0.2f, 0.75f, 0.25f};        // green: in another feature of the set
};

// doi = (doi_c, doi_d, doi_s); the level colours are scaled by `brightness` (the density).
glm::vec3 fourLevelColour(glm::vec3 context, glm::vec3 doi, const FourLevelColours& colours, float brightness);

}  // namespace facetray::lines
