// The ray parameters [t_enter, t_exit) of a ray (t >= 0) inside an axis-aligned box: the
// operations of the reference's intersectBrick (engine/volume/reference_marcher.cpp), in its order.
#ifndef FACETRAY_RAY_BOX_GLSL
#define FACETRAY_RAY_BOX_GLSL

#include "camera.glsl"

bool intersectBox(Ray ray, vec3 lo, vec3 hi, out float t_enter, out float t_exit) {
    t_enter = 0.0;
    t_exit = 3.0e38;
    for (int a = 0; a < 3; ++a) {
        const float o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0) {
            if (o < lo[a] || o > hi[a]) return false;
            continue;
        }
        const float inverse = 1.0 / d;
        const float t0 = (lo[a] - o) * inverse;
        const float t1 = (hi[a] - o) * inverse;
        t_enter = max(t_enter, min(t0, t1));
        t_exit = min(t_exit, max(t0, t1));
    }
    return t_enter < t_exit;
}

#endif
