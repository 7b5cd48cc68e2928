// The optical and boundary models, the same operations as engine/volume/optical_model.cpp
// (read the rules there). Needs march_frame.glsl included first.
#ifndef FACETRAY_OPTICAL_MODEL_GLSL
#define FACETRAY_OPTICAL_MODEL_GLSL

const float FULL_INTEREST = 1.0;  // the DOI of regular volumes (no DOI tree yet)
const float AMBIENT = 0.3;
const float DIFFUSE = 0.7;
const float SPECULAR = 0.25;
const float SHININESS = 32.0;
const uint BOUNDARY_NONE = 0u;
const uint BOUNDARY_SILHOUETTE = 1u;
const uint BOUNDARY_SHADED_BACK_SILHOUETTE_FRONT = 3u;

float tent01(float x) { return max(0.0, 1.0 - abs(2.0 * x - 1.0)); }

// Colour (rgb) and opacity per unit distance (a) of a volume sample (eq. 2.14-2.17).
vec4 classifySample(float windowed, float doi) {
    const vec4 c = lookupTransferTable(windowed, frame.mode_table_size.y);
    const float lambda = COMPOSITING_MODE == MARCH_MODE_ISO_SURFACE ? doi * tent01(windowed) : doi;
    const vec3 color = lambda * c.rgb + (1.0 - lambda) * vec3(frame.optics.y);
    return vec4(color, lambda * frame.optics.x * c.a);
}

bool drawsBoundary() {
    return BOUNDARY_STYLE != BOUNDARY_NONE && COMPOSITING_MODE != MARCH_MODE_MAXIMUM_INTENSITY;
}

// Colour and opacity of a boundary sample where the ray enters (frontFace) or leaves the mesh.
vec4 boundarySample(vec3 normal, vec3 direction, bool frontFace) {
    if (!drawsBoundary()) return vec4(0.0);
    const uint style = BOUNDARY_STYLE;
    const float lengths = length(normal) * length(direction);
    const float c = lengths > 0.0 ? min(abs(dot(normal, direction)) / lengths, 1.0) : 0.0;
    const vec3 color = frame.boundary.rgb;
    const float opacity = frame.optics.z;
    const bool silhouette = style == BOUNDARY_SILHOUETTE || (style == BOUNDARY_SHADED_BACK_SILHOUETTE_FRONT && frontFace);
    if (silhouette) return vec4(color, pow(1.0 - c, frame.optics.w) * opacity);
    const vec3 shaded = color * (AMBIENT + DIFFUSE * c) + vec3(SPECULAR * pow(c, SHININESS));
    return vec4(min(shaded, vec3(1.0)), opacity);
}

#endif
