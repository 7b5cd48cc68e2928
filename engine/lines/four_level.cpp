#include "lines/four_level.h"

#include <algorithm>

namespace facetray::lines {

glm::vec3 fourLevelColour(glm::vec3 context, glm::vec3 doi, const FourLevelColours& colours, float brightness) {
    // Means of fixed-point sums may break doi_d <= doi_s by a rounding step: clamp.
    const float alphaC = std::clamp(doi.x - doi.z, 0.0f, 1.0f);
    const float alphaS = std::clamp(doi.z - doi.y, 0.0f, 1.0f);
    const float alphaD = std::clamp(doi.y, 0.0f, 1.0f);
    glm::vec3 colour = glm::mix(context, colours.criterion * brightness, alphaC);
    colour = glm::mix(colour, colours.set * brightness, alphaS);
    return glm::mix(colour, colours.feature * brightness, alphaD);
}

}  // namespace facetray::lines
