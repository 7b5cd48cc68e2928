// Mean value interpolation in a polyhedral cell (Ju, Schaefer and Warren, "Mean value
// coordinates for closed triangular meshes", 2005; thesis §2.3.1.4 eq. 2.10-2.12), one
// boundary triangle at a time: each triangle adds its vertices' weighted values and
// weights to two running sums (eq. 2.12), so no cell's face data is held at once. The
// robust cases follow Ju et al.: a point at a vertex takes the vertex value, a point on a
// triangle its barycentric value, and a triangle whose plane holds the point outside it
// adds nothing. shaders/include/unstructured_mean_value.glsl performs the same operations.
#pragma once

#include <glm/glm.hpp>

namespace facetray::volume {

// What is interpolated at a vertex: x the scalar, y the degree of interest (both alike).
using VertexValue = glm::vec2;

struct MeanValueSums {
    VertexValue weightedValues{0.0f};
    float weights = 0.0f;
    bool exact = false;  // the point lies at a vertex or on a triangle: exactValue is the answer
    VertexValue exactValue{0.0f};
};

// Tolerance of the on-triangle test (pi - h, radians: a point closer to the triangle than about
// sqrt(1e-5), 3e-3, of its size counts as on it) and of the in-plane test (the sine of the
// dihedral angle at x's direction to a vertex). Smaller, shader and reference start to decide
// differently (1e-6: one pixel 1.5e-4 apart in TraversalPass's images).
inline constexpr float kMeanValueAngleEpsilon = 1.0e-5f;

// A vertex as seen from the point x: its distance d, the unit direction u towards it (when
// d is not 0) and its values f. The triangles of a face that share a vertex share this.
struct MeanValueVertex {
    glm::vec3 u;
    float d;
    VertexValue f;
};
MeanValueVertex meanValueVertex(const glm::vec3& x, const glm::vec3& p, VertexValue f);

// Adds the triangle (v0, v1, v2) (seen from the same x). `orientation` (+1 or -1) turns the
// triangle so that all triangles of the cell wind the same way. A point closer than
// vertexEpsilon to a vertex takes that vertex's value.
void addMeanValueTriangle(MeanValueSums& sums, const MeanValueVertex& v0, const MeanValueVertex& v1,
                          const MeanValueVertex& v2, float orientation, float vertexEpsilon);

// The interpolated value, or `fallback` where the weights cancel (a degenerate cell).
VertexValue meanValueResult(const MeanValueSums& sums, VertexValue fallback);

}  // namespace facetray::volume
