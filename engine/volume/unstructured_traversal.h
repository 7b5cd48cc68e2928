// The plain C++ reference of the unstructured-brick traversal pass: the specification that
// shaders/comp/unstructured_traverse.comp implements operation for operation.
//
// Traversal (thesis Figure 2.19): a ray starts in the cell that the ray-setup face
// reference names, at the entry depth t_entry. The inner loop visits every face of the
// current cell (docs/tsfsl-layout.md) and keeps the nearest exit: a triangle hit on the
// exit side (ray_face_intersection.h, watertight) with t > t_current, or with t up to the
// tolerance before t_current on a face not among the last kRecentFaces faces crossed (hits
// of neighbouring triangles at a shared edge differ by rounding, so a ray through an edge
// may see the next exit slightly behind; the recent faces keep it from circling round the
// edge, and the face it came in through is the most recent). Without such an exit, the
// exit hit nearest behind t_current counts, on a face not crossed recently if there is one
// (fans of non-planar faces can cut through each other or fold over themselves: the ray
// then leaves a cell before it last entered it). The outer loop samples the
// segment and steps across the exit face (negated flag) until the ray leaves the submesh
// (no cell behind), passes the far side of the brick box, or terminates early. A non-convex
// cell is simply entered again later; every step counts against 4 x cells + 64. In a brick
// of tetrahedra the cells after a layer's first are crossed by walkTetrahedron instead, which
// needs neither the tolerance nor the recent faces, and reads the brick's neighbour table
// (mesh/tsfsl/tetrahedron_table.h) where the loop above follows the TSFSL face cycle.
//
// exit_depth per pixel: floatBitsToUint(t) where the ray left the submesh inside the box
// (the next depth layer starts beyond it), kNoFurtherLayer, or a failure marker
// (kStepLimitExceeded, kExitNotFound; the accumulation keeps what was composited).
//
// Sampling: each cell segment [t0, t1) is clipped to the brick box's [tb0, tb1) (and the
// first one starts at t_entry); the clipped length len is cut into n = max(1, ceil(len /
// step)) equal sub-steps sampled at their midpoints, with opacity corrected for the
// sub-step: alpha = 1 - (1 - a)^(h / unit_distance), h = len / n, where 1 / unit_distance =
// (step / unit_distance) / step from the MarchFrame. Values per mode (SamplingMode):
//   Constant   values[local cell index]
//   Linear     s0 at t0 and s1 at t1 (barycentric on the hit triangle; a fan centroid takes
//              the mean of its ring's values), linear between, values[local vertex index]
//   MeanValue  also a mean value sample at the segment midpoint (thesis §2.4.2.3: "one mean
//              value sample at the center of each ray segment"), piecewise linear
//              t0 -> midpoint -> t1; computed in a second enumeration of the cell's faces
//   Adaptive   MeanValue where t1 - t0 exceeds the threshold, Linear elsewhere
// In a brick of tetrahedra MeanValue and Adaptive sample as Linear: the mean value interpolant
// of a tetrahedron is its barycentric one (Ju, Schaefer and Warren), linear along the segment,
// so the midpoint sample would be the mean of s0 and s1.
// In the first cell t0 and s0 come from the cell's entry-side hit nearest before t_entry
// (the ray-setup face itself for a boundary entry); without one the segment is constant s1.
// Compositing is the structured marcher's: front to back (I += T alpha c, T *= 1 - alpha,
// stop once T < termination) with colour and opacity from the optical model
// (optical_model.h), or maximum intensity of windowed samples.
// Boundary samples (optical_model.h) are composited where the ray enters the mesh (the
// first cell of a layer whose entry face carries the on-mesh-boundary bit, with t_entry in
// [tb0, tb1)) and where it leaves it (an exit face with no cell behind, t in [tb0, tb1)):
// every boundary point lies in exactly one brick box, so exactly one brick draws it (the
// faces towards other bricks' cells lie outside the box).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/tsfsl/traversal.h"
#include "volume/march_params.h"
#include "volume/ray_face_intersection.h"
#include "volume/reference_marcher.h"
#include "volume/traversal_failure.h"
#include "volume/unstructured_mean_value.h"
#include "volume/unstructured_params.h"

namespace facetray::volume {

// What the traversal reads of one brick.
struct UnstructuredBrickView {
    std::span<const uint32_t> words;
    std::span<const float> vertices;
    // (scalar, DOI) per local cell (Constant) or per local point (other modes)
    std::span<const VertexValue> values;
    UnstructuredBrickParams params;
    // Where every cell is a tetrahedron, the brick's neighbour table
    // (mesh/tsfsl/tetrahedron_table.h), made with the view: rays walk on by walkTetrahedron
    // after a layer's first cell. Empty for other bricks.
    std::vector<uint32_t> tetrahedra;
    bool walksTetrahedra() const { return !tetrahedra.empty(); }
};

// The view of a brick's arrays with `values` (per cell or point, as `sampling` needs) and the
// parameters of `sampling`.
UnstructuredBrickView brickView(const mesh::bricks::Brick& brick, std::span<const VertexValue> values,
                                const UnstructuredSampling& sampling);

// One cell's segment along a ray, for tests and diagnostics.
struct CellSegment {
    uint32_t cell;
    float t0, t1;  // unclipped: where the ray enters and leaves the cell
    float s0, s1;  // values there (point data), or the cell value twice (Constant)
};

struct LayerRayResult {
    glm::vec4 accumulation;
    uint32_t exitDepth = kNoFurtherLayer;
    // The ray's state where it failed, when isTraversalFailure(exitDepth) (pixel 0, 0: traverseLayer sets it).
    TraversalFailure failure;
};

// The inner loop of Figure 2.19: every face of `cell`, keeping the nearest exit hit (see
// above; tolerance is the absolute t tolerance, `recent` the faces crossed last, the cell's
// entry face among them) and, with findEntry, the entry-side hit
// with the largest t up to tCurrent + tolerance. closed is false when the face cycle did
// not return to its start within the brick's face bound (a corrupt array).
struct FaceHit {
    bool found = false;
    float t = 0.0f;
    uint32_t address = 0;
    bool cellInFront = true;
    uint32_t triangle = 0;  // faceTriangle index
};
struct RecentFaces {
    uint32_t address[kRecentFaces];
    uint32_t next = 0;  // slot the next crossing overwrites
    void add(uint32_t a) { address[next] = a; next = (next + 1) % kRecentFaces; }
    bool contains(uint32_t a) const;
    std::array<uint32_t, kRecentFaces> newestFirst() const;
};
struct CellCrossing {
    FaceHit exit, entry;
    uint32_t cell = 0;  // the local cell index
    bool closed = false;
};
CellCrossing crossCell(const UnstructuredBrickView& brick, const scene::Ray& ray, const ShearedRay& sheared,
                       mesh::tsfsl::FaceRef cell, float tCurrent, float tolerance, const RecentFaces& recent,
                       bool findEntry);

// A step through a tetrahedron of a brick of tetrahedra, after a layer's first cell (which
// crossCell crosses). The ray entered `cell` (its local index: the neighbour table, not the
// TSFSL array, gives its fourth vertex and what lies across its faces) through its triangle
// `entry` (a, b, c: vertex indices in the order the walk keeps them), inside it or on its
// boundary by the signs of the sheared edge functions. It leaves through one of the three
// faces through the fourth vertex d: a face (x, y, d) holds the ray where e(d, x) lies on the
// side of the orientation of (a, b, c) (the sign of e(a, b) + e(b, c) + e(c, a)) and e(d, y)
// on the other, zero counting as either (edgeFunction; e(x, y) is the entry's and holds already). Of the faces that hold
// it the walk takes one the ray is strictly inside, else one it lies on the boundary of, else
// one seen edge-on (a ray running inside a face), the first of (a, b, d), (b, c, d), (c, a, d)
// among equals. Three edge functions decide where crossCell makes four triangle tests, and
// the exit's own three give t and the barycentric value, with no tolerance: the signs are
// exact and the exit holds the ray by the same signs, so the next step starts inside its
// entry. exitEntry is the exit (x, y, d), the next cell's entry in the order the walk keeps,
// and `across` the table's word across it: the next cell, or the exit face on the boundary
// (crossing.exit names that face only there).
struct TetrahedronStep {
    CellCrossing crossing;
    VertexValue exitValue{0.0f};  // point values only (not with constant sampling)
    glm::uvec3 exitEntry{0u};
    uint32_t across = 0;
};
TetrahedronStep walkTetrahedron(const UnstructuredBrickView& brick, const ShearedRay& sheared, uint32_t cell,
                                const glm::uvec3& entry, float tCurrent);

inline uint32_t faceReference(uint32_t address, bool cellInFront) {
    return address | (cellInFront ? (1u << 30) : 0u);
}

inline constexpr glm::vec2 kWholeRay{0.0f, std::numeric_limits<float>::infinity()};

// Whether a ray the ray setup gave (entryFace, entryDepth) starts a depth layer in the brick
// of `params`: it has an entry, at a finite t before the ray leaves the brick's box and
// `interval`; tb0 and tb1 are then the box clipped to the interval (traverseRay's start,
// and the count of rays past a brick's last layer).
bool startsLayer(const UnstructuredBrickParams& params, const scene::Ray& ray, uint32_t entryFace, uint32_t entryDepth,
                 glm::vec2 interval, float& tb0, float& tb1);

// One ray through one depth layer of one brick, continuing from `accumulation`. entryDepth
// is floatBitsToUint(t_entry). Samples and boundary only inside `interval` (near, far): the
// volume between two surface layers (surface_layers.h). When `segments` is given, every cell
// segment is appended.
LayerRayResult traverseRay(const MarchFrame& frame, std::span<const glm::vec4> table, const UnstructuredBrickView& brick,
                           const scene::Ray& ray, uint32_t entryFace, uint32_t entryDepth, glm::vec4 accumulation,
                           glm::vec2 interval = kWholeRay, std::vector<CellSegment>* segments = nullptr);

// Every pixel of one depth layer: entry images in, accumulation updated, exit depths out
// (row-major like the images), each ray limited to its interval (empty: the whole ray). Rows
// are split over `threads`; the result does not depend on it. Returns the failed ray of the
// lowest pixel index, if any.
std::optional<TraversalFailure> traverseLayer(const MarchFrame& frame, std::span<const glm::vec4> table,
                                              const UnstructuredBrickView& brick, std::span<const uint32_t> entryFace,
                                              std::span<const uint32_t> entryDepth, AccumulationImage& image,
                                              std::vector<uint32_t>& exitDepth, unsigned threads = 1,
                                              std::span<const glm::vec2> intervals = {});

}  // namespace facetray::volume
