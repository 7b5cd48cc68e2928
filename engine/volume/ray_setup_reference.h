// Brick ray setup (thesis §2.4.2.2), plain C++: for every pixel, the submesh boundary face
// where the pixel's ray enters one brick's submesh, per depth layer. The GPU passes in
// ray_setup_pass.h compute the same images; this is their specification.
//
// A ray enters through a boundary entry face where it moves along the face's stored normal
// (docs/tsfsl-layout.md: the normal of a boundary entry points into the submesh). Per pixel
// the result is the nearest such hit with t > tMin(pixel): layer 0 uses tMin = 0, each later
// layer the t where the previous layer's traversal left the submesh, so non-convex
// submeshes are entered once per layer (depth peeling). Equal t: the smaller face
// reference wins. Triangles are tested with ray_face_intersection.h (watertight), quads as
// (v0,v1,v2) + (v0,v2,v3), fans as (centroid, v(i), v(i+1)).
//
// A brick's cells reach beyond its kD-tree box, and only the part of the ray inside the box
// counts: with that box (walkTo), rays are walked to it (Figure 2.18). A ray that misses the
// box has no entry. One that meets it at tBox (0 where it starts inside) and crosses the
// submesh boundary between tMin and tBox starts at the last of those crossings if that one
// enters (the ray is inside the submesh where it meets the box, cases 0 and 1; the
// traversal walks it there); otherwise (or without crossings) at the nearest entering hit
// from tBox on (cases 2-4). Leaving crossings are the hits on triangles facing away from the
// camera, tested turned around; only triangles reaching outside the (closed) box are tested
// for crossings, the hits of one inside it count from tBox on. A leaving crossing less than
// kCrossingOrderTolerance (relative) beyond an entering one counts as before it, so that
// where the two meet the ray is taken as inside: a wrong "inside" only costs the traversal a
// walk out of the submesh and the next layer, a wrong "outside" would skip the box up to the
// next entry.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/bricks/bricked_mesh.h"
#include "scene/camera.h"

namespace facetray::volume {

// A face reference: header address (bits 0-23), flag (bit 30, 1: the cell in front) and
// bit 31 set when the face lies on the mesh boundary (where the boundary is drawn).
inline constexpr uint32_t kNoFaceReference = 0xFFFFFFFFu;
inline constexpr uint32_t kFaceReferenceAddressMask = 0x00FFFFFFu;
inline constexpr uint32_t kFaceReferenceFlagBit = 1u << 30;
inline constexpr uint32_t kFaceReferenceOnMeshBoundaryBit = 1u << 31;

// In a boundaryFaces entry: rasterise the face's triangles turned around (normals out of the
// submesh). Boundary shells set it on their exit list, so that one face array serves both.
inline constexpr uint32_t kBoundaryEntryTurnedAroundBit = 1u << 29;

// The face reference a ray entering through a boundaryFaces entry starts with.
constexpr uint32_t entryFaceReference(uint32_t boundaryEntry) {
    return boundaryEntry & (kFaceReferenceAddressMask | kFaceReferenceFlagBit | kFaceReferenceOnMeshBoundaryBit);
}

struct RaySetupLayer {
    uint32_t width, height;
    std::vector<uint32_t> entryFace;  // per pixel, row-major from the top; kNoFaceReference: no entry
    std::vector<float> entryT;        // t along the unit-direction camera ray; +infinity: no entry
};

inline constexpr float kCrossingOrderTolerance = 1e-5f;

// The box a brick's rays are walked to, in the floats the traversal clips with
// (UnstructuredBrickParams::box_min, box_max).
struct SetupBox {
    glm::vec3 lo{0.0f}, hi{0.0f};
};

// Per pixel, row-major from the top: tMin[i] is where this layer starts (+infinity: skip).
// Throws std::invalid_argument when tMin does not hold width * height values, and
// std::runtime_error when a boundary entry or face names a word or vertex outside the brick.
RaySetupLayer referenceRaySetup(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera, uint32_t width,
                                uint32_t height, std::span<const float> tMin,
                                const std::optional<SetupBox>& walkTo = std::nullopt);

// One triangle of a boundary entry face, in the stored orientation (normal into the submesh),
// or turned around where the entry says so.
struct BoundaryTriangle {
    glm::vec3 p0, p1, p2;
    uint32_t faceReference;
};

// The triangulated submesh boundary of a brick, extracted from its TSFSL words, in
// boundaryFaces order. Throws std::runtime_error as referenceRaySetup.
std::vector<BoundaryTriangle> boundaryTriangles(const mesh::bricks::Brick& brick);

// Inclusive pixel ranges x0..x1, y0..y1; empty when x0 > x1 or y0 > y1.
struct PixelRect {
    int32_t x0, y0, x1, y1;
    bool empty() const { return x0 > x1 || y0 > y1; }
    uint32_t width() const { return empty() ? 0u : uint32_t(x1 - x0 + 1); }
    uint32_t height() const { return empty() ? 0u : uint32_t(y1 - y0 + 1); }
};

inline PixelRect wholeImage(uint32_t width, uint32_t height) { return {0, 0, int32_t(width) - 1, int32_t(height) - 1}; }

// The pixels whose centre rays can hit the convex hull of `points` with t > 0: the bounding
// box of their projections, rounded outwards, clamped to the image. The whole image when a
// point lies on or behind the eye plane while another lies in front; empty when all lie
// behind.
PixelRect projectedPixelRect(const scene::PackedCamera& camera, uint32_t width, uint32_t height,
                             std::span<const glm::vec3> points);

// The same for a triangle, but tight when it crosses the eye plane: with perspective such a
// triangle is first clipped to the view frustum (widened by a pixel), so only what lies in
// view is projected. The whole image only when the clipped triangle reaches the eye itself.
// shaders/include/ray_setup.glsl (projectedTriangleRect) performs the same operations.
PixelRect projectedTriangleRect(const scene::PackedCamera& camera, uint32_t width, uint32_t height,
                                const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

// Whether no camera ray can cross the triangle along its normal: the triangle faces away
// from the eye (perspective) or the view direction (orthographic) by clearly more than
// rounding could turn around (cosine below -kBackFacingCosine). Such triangles are skipped
// before rasterising; nearly edge-on ones are left to the exact test.
inline constexpr float kBackFacingCosine = 1e-3f;
bool facesAwayFromCamera(const scene::PackedCamera& camera, const glm::vec3& p0, const glm::vec3& p1,
                         const glm::vec3& p2);

// The pixels a brick box covers on screen (to limit a brick's passes to them).
PixelRect projectedBoxRect(const scene::PackedCamera& camera, uint32_t width, uint32_t height, const mesh::Bounds& box);

}  // namespace facetray::volume
