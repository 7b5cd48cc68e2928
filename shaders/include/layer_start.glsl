// Whether a ray starts a depth layer in a brick: startsLayer of
// engine/volume/unstructured_traversal.h, less its test for an entry face, which the including
// shader makes before it loads the entry depth. Needs ray_box.glsl included first.
#ifndef FACETRAY_LAYER_START_GLSL
#define FACETRAY_LAYER_START_GLSL

// An entry at a finite tEntry before the ray leaves the box [lo, hi] and its interval (near,
// far); tb0 and tb1 are then the box clipped to the interval.
bool startsLayer(Ray ray, vec3 lo, vec3 hi, float tEntry, vec2 interval, out float tb0, out float tb1) {
    tb0 = 0.0;
    tb1 = 0.0;
    if (isnan(tEntry) || isinf(tEntry)) return false;
    if (!intersectBox(ray, lo, hi, tb0, tb1)) return false;
    tb0 = max(tb0, interval.x);
    tb1 = min(tb1, interval.y);
    return tEntry < tb1;
}

#endif
