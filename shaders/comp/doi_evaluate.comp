#version 460
#extension GL_GOOGLE_include_directive : require
// The degree of interest of every data item from the feature definition tree: the same
// operations as evaluateDoi in engine/doi/feature_tree.cpp (read the rules there) and, for a
// view, evaluateViewDoi in engine/doi/view_doi.cpp.
//   binding 0  storage buffer  float columns[]   criterion k's value of item i at k * items + i
//   binding 1  storage buffer  Criterion criteria[]   in feature order
//   binding 2  storage buffer  float doi[]       written: doi_s of item i at i; for a view also
//                                                doi_d at items + i and doi_c at 2 items + i
//   binding 3  storage buffer  items, criteria, AND norm (0 min, 1 product), OR norm (0 max, 1 probabilistic sum);
//                              view: outputs (1 or 3), the view's feature, 1 if the view owns criteria, 0
// Local size 64; dispatch ceil(items / 64).
#include "dispatch_parameters.glsl"

layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

struct Criterion {
    vec4 brush;  // inner lo, inner hi, outer lo, outer hi
    uvec4 info;  // feature index, inverted, 1 if the view owns it, 0
};

layout(std430, set = 0, binding = 0) readonly buffer Columns { float columns[]; };
layout(std430, set = 0, binding = 1) readonly buffer Criteria { Criterion criteria[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Doi { float doi[]; };

struct Counts {
    uvec4 counts;  // items, criteria, AND norm, OR norm
    uvec4 view;    // outputs, view feature, view owns criteria, 0
};
DISPATCH_PARAMETERS(3) CountsBuffer { Counts values; } paramsBuffer;
Counts params;  // copied at the start of main (dispatch_parameters.glsl)

float brushDoi(Criterion c, float v) {
    float d = 0.0;
    if (v >= c.brush.x && v <= c.brush.y)
        d = 1.0;
    else if (v > c.brush.z && v < c.brush.x)
        d = (v - c.brush.z) / (c.brush.x - c.brush.z);
    else if (v > c.brush.y && v < c.brush.w)
        d = (c.brush.w - v) / (c.brush.w - c.brush.y);
    return c.info.y != 0u ? 1.0 - d : d;
}

float fuzzyAnd(float a, float b) { return params.counts.z == 0u ? min(a, b) : a * b; }
float fuzzyOr(float a, float b) { return params.counts.w == 0u ? max(a, b) : a + b - a * b; }

void main() {
    params = paramsBuffer.values;
    const uint i = gl_GlobalInvocationID.x;
    const uint items = params.counts.x;
    if (i >= items) return;
    float setDoi = 0.0;
    float featureDoi = 1.0;
    float viewFeature = 0.0, viewCriterion = 1.0;
    for (uint k = 0u; k < params.counts.y; ++k) {
        const Criterion c = criteria[k];
        const float d = brushDoi(c, columns[k * items + i]);
        featureDoi = fuzzyAnd(featureDoi, d);
        if (c.info.z != 0u) viewCriterion = fuzzyAnd(viewCriterion, d);
        if (k + 1u == params.counts.y || criteria[k + 1u].info.x != c.info.x) {
            setDoi = fuzzyOr(setDoi, featureDoi);
            if (c.info.x == params.view.y) viewFeature = featureDoi;
            featureDoi = 1.0;
        }
    }
    doi[i] = setDoi;
    if (params.view.x == 3u) {
        // A view without criteria of its own shows the feature set as its feature.
        const bool owns = params.view.z != 0u;
        doi[items + i] = owns ? viewFeature : setDoi;
        doi[2u * items + i] = owns ? viewCriterion : setDoi;
    }
}
