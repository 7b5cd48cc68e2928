// The four-level focus+context colouring (eq. 3.1) of engine/lines/four_level.cpp
// (fourLevelColour): keep the two in step.
#ifndef FOUR_LEVEL_GLSL
#define FOUR_LEVEL_GLSL

// doi = (doi_c, doi_d, doi_s); colours: criterion (yellow), feature (red), set (green).
vec3 fourLevelColour(vec3 context, vec3 doi, vec3 criterionColour, vec3 featureColour, vec3 setColour, float brightness) {
    const float alphaC = clamp(doi.x - doi.z, 0.0, 1.0);
    const float alphaS = clamp(doi.z - doi.y, 0.0, 1.0);
    const float alphaD = clamp(doi.y, 0.0, 1.0);
    vec3 colour = mix(context, criterionColour * brightness, alphaC);
    colour = mix(colour, setColour * brightness, alphaS);
    return mix(colour, featureColour * brightness, alphaD);
}

#endif
