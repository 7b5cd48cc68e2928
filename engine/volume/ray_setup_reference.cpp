#include "volume/ray_setup_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "mesh/tsfsl/layout.h"
#include "volume/ray_face_intersection.h"
#include "volume/reference_marcher.h"
#include "volume/unstructured_face_geometry.h"

namespace facetray::volume {

namespace {

// Outward rounding slack in pixels, so projection rounding never drops a pixel centre.
constexpr float kPixelMargin = 0.01f;
// A point this close to the eye plane (relative to its distance) projects too far out to
// bound; the triangle then gets the whole image.
constexpr float kEyePlaneTolerance = 1e-6f;

glm::vec3 vertexAt(const mesh::tsfsl::PackedTsfsl& tsfsl, uint32_t index, size_t entry) {
    if (index >= tsfsl.vertexCount())
        throw std::runtime_error("ray setup: boundary entry " + std::to_string(entry) + " names vertex " +
                                 std::to_string(index) + " of a brick with " + std::to_string(tsfsl.vertexCount()) +
                                 " vertices");
    return {tsfsl.vertices[3 * size_t(index)], tsfsl.vertices[3 * size_t(index) + 1],
            tsfsl.vertices[3 * size_t(index) + 2]};
}

// A triangle clipped by four planes has at most 3 + 4 vertices.
constexpr uint32_t kMaxClippedVertices = 7;

// The pixels whose centres lie in [uMin, uMax] x [vMin, vMax] (pixel x has its centre at
// u = x + 0.5), rounded outwards, clamped before converting so nothing overflows.
PixelRect pixelsCovering(float uMin, float vMin, float uMax, float vMax, uint32_t width, uint32_t height) {
    auto low = [](float c, uint32_t size) {
        return std::max(int32_t(std::floor(std::clamp(c - 0.5f - kPixelMargin, -1.0f, float(size)))), 0);
    };
    auto high = [](float c, uint32_t size) {
        return std::min(int32_t(std::ceil(std::clamp(c - 0.5f + kPixelMargin, -1.0f, float(size)))),
                        int32_t(size) - 1);
    };
    return {low(uMin, width), low(vMin, height), high(uMax, width), high(vMax, height)};
}

}  // namespace

std::vector<BoundaryTriangle> boundaryTriangles(const mesh::bricks::Brick& brick) {
    const mesh::tsfsl::PackedTsfsl& tsfsl = brick.tsfsl;
    std::vector<BoundaryTriangle> triangles;
    for (size_t e = 0; e < brick.boundaryFaces.size(); ++e) {
        const uint32_t entry = brick.boundaryFaces[e];
        const uint32_t address = entry & kFaceReferenceAddressMask;
        if (address >= tsfsl.words.size() ||
            address + 1 + mesh::tsfsl::sizeOf(tsfsl.words[address]) > tsfsl.words.size())
            throw std::runtime_error("ray setup: boundary entry " + std::to_string(e) + " names face address " +
                                     std::to_string(address) + " outside the brick's " +
                                     std::to_string(tsfsl.words.size()) + " words");
        const uint32_t reference = entryFaceReference(entry);
        const uint32_t header = tsfsl.words[address];
        if (mesh::tsfsl::sizeOf(header) < 3)
            throw std::runtime_error("ray setup: boundary entry " + std::to_string(e) + " names face address " +
                                     std::to_string(address) + " whose header holds fewer than 3 vertex words");
        for (uint32_t i = 0; i < faceTriangleCount(header); ++i) {
            glm::uvec3 v = faceTriangle(tsfsl.words, address, header, i);
            if (entry & kBoundaryEntryTurnedAroundBit) std::swap(v[1], v[2]);
            triangles.push_back({vertexAt(tsfsl, v[0], e), vertexAt(tsfsl, v[1], e), vertexAt(tsfsl, v[2], e), reference});
        }
    }
    return triangles;
}

PixelRect projectedPixelRect(const scene::PackedCamera& camera, uint32_t width, uint32_t height,
                             std::span<const glm::vec3> points) {
    const PixelRect whole{0, 0, int32_t(width) - 1, int32_t(height) - 1};
    const bool orthographic = camera.eye.w != 0.0f;
    const glm::vec3 eye(camera.eye), forward(camera.forward), corner(camera.corner);
    const glm::vec3 dx(camera.pixel_dx), dy(camera.pixel_dy);
    const float dxx = glm::dot(dx, dx), dyy = glm::dot(dy, dy);
    float uMin = std::numeric_limits<float>::max(), vMin = uMin, uMax = -uMin, vMax = -uMin;
    bool anyInFront = false, anyNearEyePlane = false;
    for (const glm::vec3& p : points) {
        const glm::vec3 q = p - eye;
        const float depth = glm::dot(q, forward);
        anyInFront = anyInFront || depth > 0.0f;
        glm::vec3 onPlane = q - corner;  // orthographic: the offset from the top-left corner
        if (!orthographic) {
            if (depth <= kEyePlaneTolerance * glm::length(q)) {
                anyNearEyePlane = true;
                continue;
            }
            onPlane = q / depth - corner;  // perspective: on the image plane at distance 1
        }
        const float u = glm::dot(onPlane, dx) / dxx, v = glm::dot(onPlane, dy) / dyy;
        uMin = std::min(uMin, u), uMax = std::max(uMax, u);
        vMin = std::min(vMin, v), vMax = std::max(vMax, v);
    }
    if (!anyInFront) return {0, 0, -1, -1};
    if (anyNearEyePlane) return whole;
    return pixelsCovering(uMin, vMin, uMax, vMax, width, height);
}

PixelRect projectedTriangleRect(const scene::PackedCamera& camera, uint32_t width, uint32_t height,
                                const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    const glm::vec3 points[3] = {p0, p1, p2};
    const glm::vec3 eye(camera.eye), forward(camera.forward), corner(camera.corner);
    bool allInFront = true;
    for (const glm::vec3& p : points)
        allInFront = allInFront && glm::dot(p - eye, forward) > kEyePlaneTolerance * glm::length(p - eye);
    if (camera.eye.w != 0.0f || allInFront) return projectedPixelRect(camera, width, height, points);
    // Each vertex as (u * depth, v * depth, depth), u and v in pixels from the top-left image
    // corner: linear in the position, so clipping can interpolate these directly.
    const glm::vec3 dx(camera.pixel_dx), dy(camera.pixel_dy);
    const float dxx = glm::dot(dx, dx), dyy = glm::dot(dy, dy);
    const float cornerU = glm::dot(corner, dx) / dxx, cornerV = glm::dot(corner, dy) / dyy;
    glm::vec3 polygon[kMaxClippedVertices], clipped[kMaxClippedVertices];
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 q = points[k] - eye;
        const float depth = glm::dot(q, forward);
        polygon[k] = {glm::dot(q, dx) / dxx - depth * cornerU, glm::dot(q, dy) / dyy - depth * cornerV, depth};
    }
    // Sutherland-Hodgman against -1 <= u <= width + 1 and -1 <= v <= height + 1, i.e. the
    // planes a * h.x + b * h.y + c * h.z >= 0 through the eye.
    const glm::vec3 planes[4] = {{1.0f, 0.0f, 1.0f}, {-1.0f, 0.0f, float(width) + 1.0f},
                                 {0.0f, 1.0f, 1.0f}, {0.0f, -1.0f, float(height) + 1.0f}};
    uint32_t n = 3;
    for (const glm::vec3& plane : planes) {
        uint32_t m = 0;
        for (uint32_t i = 0; i < n; ++i) {
            const glm::vec3 current = polygon[i], next = polygon[(i + 1) % n];
            const float fc = glm::dot(plane, current), fn = glm::dot(plane, next);
            if (fc >= 0.0f) clipped[m++] = current;
            if ((fc >= 0.0f) != (fn >= 0.0f)) clipped[m++] = current + (fc / (fc - fn)) * (next - current);
        }
        n = m;
        std::copy(clipped, clipped + n, polygon);
    }
    if (n == 0) return {0, 0, -1, -1};
    float uMin = std::numeric_limits<float>::max(), vMin = uMin, uMax = -uMin, vMax = -uMin;
    for (uint32_t i = 0; i < n; ++i) {
        // In the widened frustum depth >= 0, and depth 0 only at the eye.
        if (!(polygon[i].z > 0.0f)) return {0, 0, int32_t(width) - 1, int32_t(height) - 1};
        const float u = polygon[i].x / polygon[i].z, v = polygon[i].y / polygon[i].z;
        uMin = std::min(uMin, u), uMax = std::max(uMax, u);
        vMin = std::min(vMin, v), vMax = std::max(vMax, v);
    }
    return pixelsCovering(uMin, vMin, uMax, vMax, width, height);
}

bool facesAwayFromCamera(const scene::PackedCamera& camera, const glm::vec3& p0, const glm::vec3& p1,
                         const glm::vec3& p2) {
    const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    // Perspective: every ray from the eye meets the plane with the sign of dot(n, p0 - eye).
    const glm::vec3 view = camera.eye.w != 0.0f ? glm::vec3(camera.forward) : p0 - glm::vec3(camera.eye);
    return glm::dot(n, view) < -kBackFacingCosine * glm::length(n) * glm::length(view);
}

PixelRect projectedBoxRect(const scene::PackedCamera& camera, uint32_t width, uint32_t height, const mesh::Bounds& box) {
    glm::vec3 corners[8];
    for (int i = 0; i < 8; ++i)
        corners[i] = glm::vec3((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y,
                               (i & 4) ? box.hi.z : box.lo.z);
    return projectedPixelRect(camera, width, height, corners);
}

RaySetupLayer referenceRaySetup(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera, uint32_t width,
                                uint32_t height, std::span<const float> tMin, const std::optional<SetupBox>& walkTo) {
    const size_t pixels = size_t(width) * height;
    if (tMin.size() != pixels)
        throw std::invalid_argument("referenceRaySetup: tMin holds " + std::to_string(tMin.size()) +
                                    " values for a " + std::to_string(width) + "x" + std::to_string(height) +
                                    " image");
    constexpr float kNone = std::numeric_limits<float>::infinity();
    RaySetupLayer layer{width, height, std::vector<uint32_t>(pixels, kNoFaceReference),
                        std::vector<float>(pixels, kNone)};
    // Per pixel: where the ray meets the box (0 without one; infinity where it misses it),
    // and the last entering (with its face) and leaving crossings before it (0: none).
    std::vector<float> tBox(pixels, 0.0f), lastEntering(pixels, 0.0f), lastLeaving(pixels, 0.0f);
    std::vector<uint32_t> lastEnteringFace(pixels, kNoFaceReference);
    std::vector<ShearedRay> rays;
    rays.reserve(pixels);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const scene::Ray ray = scene::packedCameraRay(camera, x, y);
            rays.push_back(shearRay(ray.origin, ray.direction));
            if (!walkTo) continue;
            float tExit;
            if (!intersectBox(ray, walkTo->lo, walkTo->hi, tBox[size_t(y) * width + x], tExit))
                tBox[size_t(y) * width + x] = kNone;
        }
    // Rasterise: each boundary triangle visits the pixels its projection may cover.
    for (const BoundaryTriangle& tri : boundaryTriangles(brick)) {
        // Turned away from the camera, a face is only crossed leaving the submesh; turned
        // around, the ray moves along its normal there.
        const bool leaving = facesAwayFromCamera(camera, tri.p0, tri.p1, tri.p2);
        // A triangle in the box (closed) has its hits there, from where the ray meets it on.
        const bool crossesBeforeBox =
            walkTo && !(glm::all(glm::greaterThanEqual(glm::min(glm::min(tri.p0, tri.p1), tri.p2), walkTo->lo)) &&
                        glm::all(glm::lessThanEqual(glm::max(glm::max(tri.p0, tri.p1), tri.p2), walkTo->hi)));
        if (leaving && !crossesBeforeBox) continue;
        const glm::vec3& p1 = leaving ? tri.p2 : tri.p1;
        const glm::vec3& p2 = leaving ? tri.p1 : tri.p2;
        const PixelRect rect = projectedTriangleRect(camera, width, height, tri.p0, p1, p2);
        for (int32_t y = rect.y0; y <= rect.y1; ++y)
            for (int32_t x = rect.x0; x <= rect.x1; ++x) {
                const size_t i = size_t(y) * width + size_t(x);
                if (!(tMin[i] < kNone) || (crossesBeforeBox && !(tBox[i] < kNone))) continue;
                float t;
                if (!intersectAlongNormal(rays[i], tri.p0, p1, p2, t) || !(t > tMin[i])) continue;
                if (crossesBeforeBox && t < tBox[i]) {
                    if (leaving) {
                        lastLeaving[i] = std::max(lastLeaving[i], t);
                    } else if (t > lastEntering[i] ||
                               (t == lastEntering[i] && tri.faceReference < lastEnteringFace[i])) {
                        lastEntering[i] = t;
                        lastEnteringFace[i] = tri.faceReference;
                    }
                } else if (!leaving && (t < layer.entryT[i] ||
                                        (t == layer.entryT[i] && tri.faceReference < layer.entryFace[i]))) {
                    layer.entryT[i] = t;
                    layer.entryFace[i] = tri.faceReference;
                }
            }
    }
    for (size_t i = 0; i < pixels; ++i)
        if (lastEntering[i] > 0.0f &&
            (lastLeaving[i] == 0.0f || lastEntering[i] >= lastLeaving[i] * (1.0f - kCrossingOrderTolerance))) {
            layer.entryT[i] = lastEntering[i];
            layer.entryFace[i] = lastEnteringFace[i];
        }
    return layer;
}

}  // namespace facetray::volume
