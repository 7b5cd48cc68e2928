// Mean value interpolation one triangle at a time: the operations of
// engine/volume/unstructured_mean_value.cpp (Ju, Schaefer and Warren's robust form).
#ifndef FACETRAY_UNSTRUCTURED_MEAN_VALUE_GLSL
#define FACETRAY_UNSTRUCTURED_MEAN_VALUE_GLSL

const float MEAN_VALUE_ANGLE_EPSILON = 1.0e-5;
const float MEAN_VALUE_PI = 3.14159265358979;

// Values interpolated together: x the scalar, y the degree of interest.
struct MeanValueSums {
    vec2 weightedValues;
    float weights;
    bool exact;
    vec2 exactValue;
};

// A vertex as seen from the point x: the distance d, the unit direction u towards it (when d
// is not 0) and its values f. Triangles that share a vertex share this.
struct MeanValueVertex {
    vec3 u;
    float d;
    vec2 f;
};

MeanValueVertex meanValueVertex(vec3 x, vec3 p, vec2 f) {
    const float d = length(p - x);
    return MeanValueVertex((p - x) / d, d, f);
}

void addMeanValueTriangle(inout MeanValueSums sums, MeanValueVertex v0, MeanValueVertex v1, MeanValueVertex v2,
                          float orientation, float vertexEpsilon) {
    if (sums.exact) return;
    const MeanValueVertex v[3] = MeanValueVertex[3](v0, v1, v2);
    float d[3];
    vec3 u[3];
    vec2 f[3];
    for (int i = 0; i < 3; ++i) {
        d[i] = v[i].d;
        f[i] = v[i].f;
        if (d[i] < vertexEpsilon) {
            sums.exact = true;
            sums.exactValue = f[i];
            return;
        }
        u[i] = v[i].u;
    }
    // theta[i] from the chord l between the other two directions (its half angle's sine is
    // l / 2), by atan2, and the sines from the half angles' sines and cosines, as the reference.
    float theta[3], halfSin[3], halfCos[3], sinTheta[3];
    for (int i = 0; i < 3; ++i) {
        const float l = length(u[(i + 1) % 3] - u[(i + 2) % 3]);
        halfSin[i] = min(l * 0.5, 1.0);
        halfCos[i] = sqrt(max(0.0, 1.0 - halfSin[i] * halfSin[i]));
        theta[i] = 2.0 * atan(halfSin[i], halfCos[i]);
        sinTheta[i] = 2.0 * halfSin[i] * halfCos[i];
    }
    const float h = 0.5 * (theta[0] + theta[1] + theta[2]);
    if (MEAN_VALUE_PI - h < MEAN_VALUE_ANGLE_EPSILON) {
        vec2 wf = vec2(0.0);
        float ws = 0.0;
        for (int i = 0; i < 3; ++i) {
            const float w = sinTheta[i] * d[(i + 2) % 3] * d[(i + 1) % 3];
            wf += w * f[i];
            ws += w;
        }
        sums.exact = true;
        sums.exactValue = ws > 0.0 ? wf / ws : (f[0] + f[1] + f[2]) / 3.0;
        return;
    }
    // The dihedral angles' sines from the spherical triangle's volume, as the reference.
    const float volume = dot(cross(u[0], u[1]), u[2]) * orientation;
    float c[3], s[3];
    for (int i = 0; i < 3; ++i) {
        const int next = (i + 1) % 3, prev = (i + 2) % 3;
        // sin(h) and sin(h - theta[i]), h the sum of the three half angles.
        const float sinPair = halfSin[next] * halfCos[prev] + halfCos[next] * halfSin[prev];
        const float cosPair = halfCos[next] * halfCos[prev] - halfSin[next] * halfSin[prev];
        const float sinH = sinPair * halfCos[i] + cosPair * halfSin[i];
        const float sinHMinusTheta = sinPair * halfCos[i] - cosPair * halfSin[i];
        const float sinSides = sinTheta[next] * sinTheta[prev];  // of the two sides meeting at u[i]
        c[i] = (2.0 * sinH * sinHMinusTheta) / sinSides - 1.0;
        s[i] = volume / sinSides;
        if (!(abs(s[i]) > MEAN_VALUE_ANGLE_EPSILON)) return;
    }
    for (int i = 0; i < 3; ++i) {
        const int next = (i + 1) % 3, prev = (i + 2) % 3;
        const float w = (theta[i] - c[next] * theta[prev] - c[prev] * theta[next]) / (d[i] * sinTheta[next] * s[prev]);
        sums.weightedValues += w * f[i];
        sums.weights += w;
    }
}

vec2 meanValueResult(MeanValueSums sums, vec2 fallback) {
    if (sums.exact) return sums.exactValue;
    const vec2 value = sums.weightedValues / sums.weights;
    return !any(isnan(value)) && !any(isinf(value)) && abs(sums.weights) > 1.0e-30 ? value : fallback;
}

#endif
