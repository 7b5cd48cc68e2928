#include "ray_setup/ray_setup_support.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/generators/generate.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "volume/ray_face_intersection.h"

namespace facetray::ray_setup_test {

using volume::BoundaryTriangle;
using volume::RaySetupLayer;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

}  // namespace

mesh::Mesh voxelMesh(glm::uvec3 dims, const std::function<bool(glm::uvec3)>& occupied) {
    mesh::Mesh m;
    m.sourceName = "voxelMesh";
    auto pointIndex = [&](glm::uvec3 p) { return p.x + (dims.x + 1) * (p.y + (dims.y + 1) * p.z); };
    for (uint32_t k = 0; k <= dims.z; ++k)
        for (uint32_t j = 0; j <= dims.y; ++j)
            for (uint32_t i = 0; i <= dims.x; ++i) m.points.emplace_back(i, j, k);
    std::vector<int32_t> cellOf(size_t(dims.x) * dims.y * dims.z, mesh::kNoCell);
    auto cellIndex = [&](glm::uvec3 c) { return c.x + dims.x * (c.y + dims.y * c.z); };
    auto cellAt = [&](glm::ivec3 c) {
        if (glm::any(glm::lessThan(c, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(c, glm::ivec3(dims))))
            return mesh::kNoCell;
        return cellOf[cellIndex(glm::uvec3(c))];
    };
    for (uint32_t k = 0; k < dims.z; ++k)
        for (uint32_t j = 0; j < dims.y; ++j)
            for (uint32_t i = 0; i < dims.x; ++i)
                if (occupied({i, j, k})) cellOf[cellIndex({i, j, k})] = int32_t(m.cellCount++);
    for (uint32_t k = 0; k < dims.z; ++k)
        for (uint32_t j = 0; j < dims.y; ++j)
            for (uint32_t i = 0; i < dims.x; ++i) {
                const glm::ivec3 c(i, j, k);
                const int32_t cell = cellAt(c);
                if (cell == mesh::kNoCell) continue;
                for (int a = 0; a < 3; ++a) {
                    const int b = (a + 1) % 3, d = (a + 2) % 3;
                    glm::ivec3 ea(0), eb(0), ed(0);
                    ea[a] = 1, eb[b] = 1, ed[d] = 1;
                    // The face on the +a side: counter-clockwise about +a (e_b x e_d = e_a).
                    const glm::uvec3 base(c + ea);
                    uint32_t plus[4] = {pointIndex(base), pointIndex(base + glm::uvec3(eb)),
                                        pointIndex(base + glm::uvec3(eb + ed)), pointIndex(base + glm::uvec3(ed))};
                    m.addFace(plus, 4, cell, cellAt(c + ea));  // interior or boundary, normal out of `cell`
                    if (cellAt(c - ea) == mesh::kNoCell) {
                        const glm::uvec3 low(c);
                        uint32_t minus[4] = {pointIndex(low), pointIndex(low + glm::uvec3(ed)),
                                             pointIndex(low + glm::uvec3(eb + ed)), pointIndex(low + glm::uvec3(eb))};
                        m.addFace(minus, 4, cell, mesh::kNoCell);
                    }
                }
            }
    return m;
}

mesh::Mesh lShapedBlock() {
    return voxelMesh({4, 4, 1}, [](glm::uvec3 c) { return c.x < 2 || c.y < 2; });
}

scene::Camera eyeInsideTheL() {
    scene::Camera camera;
    camera.position = {1.0f, 3.5f, 0.5f};
    camera.focal_point = {3.0f, 1.0f, 0.5f};
    camera.view_up = {0, 0, 1};
    camera.view_angle_deg = 100.0f;
    return camera;
}

scene::Camera eyeInside(const mesh::Mesh& mesh) {
    scene::Camera camera;
    camera.position = glm::vec3(mesh::meshBounds(mesh).center());
    camera.focal_point = camera.position + glm::vec3(-0.6f, -1.0f, -0.45f);
    camera.view_up = {0, 0, 1};
    camera.view_angle_deg = 90.0f;
    return camera;
}

scene::Camera gridAlignedHeadOn() {
    // 64 pixels over 2 * parallel_scale = 8 units; the image's left edge at x = -2 - 1/16.
    scene::Camera camera;
    camera.projection = scene::Projection::Orthographic;
    camera.parallel_scale = 4.0f;
    camera.focal_point = {1.9375f, 2.0625f, 2.0f};
    camera.position = {1.9375f, 2.0625f, 10.0f};
    return camera;
}

mesh::Mesh loadTestMesh(const std::string& source) {
    if (source == "hotRoomDual") return mesh::readOpenFoamCase(std::string(FACETRAY_SHARED_DATA_DIR) + "/hotRoomDual");
    return mesh::generateMesh(source);
}

mesh::bricks::Brick wholeMeshBrick(const mesh::Mesh& mesh) {
    mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(mesh, mesh.cellCount + 1);
    return std::move(bricked.bricks.at(0));
}

scene::Camera viewOf(const mesh::Bounds& box, glm::vec3 direction, scene::Projection projection) {
    scene::Camera camera;
    camera.projection = projection;
    camera.focal_point = glm::vec3(box.center());
    camera.position = camera.focal_point - glm::normalize(direction);
    camera.view_up = std::abs(glm::normalize(direction).z) > 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    camera.frameBounds(glm::vec3(box.lo), glm::vec3(box.hi));
    return camera;
}

RaySetupLayer bruteForceRaySetup(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera, uint32_t width,
                                 uint32_t height, std::span<const float> tMin) {
    const std::vector<BoundaryTriangle> triangles = volume::boundaryTriangles(brick);
    RaySetupLayer layer{width, height, std::vector<uint32_t>(size_t(width) * height, volume::kNoFaceReference),
                        std::vector<float>(size_t(width) * height, kInfinity)};
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t i = size_t(y) * width + x;
            if (!(tMin[i] < kInfinity)) continue;
            const scene::Ray ray = scene::packedCameraRay(camera, x, y);
            const volume::ShearedRay sheared = volume::shearRay(ray.origin, ray.direction);
            for (const BoundaryTriangle& tri : triangles) {
                float t;
                if (!volume::intersectAlongNormal(sheared, tri.p0, tri.p1, tri.p2, t) || !(t > tMin[i])) continue;
                if (t < layer.entryT[i] || (t == layer.entryT[i] && tri.faceReference < layer.entryFace[i])) {
                    layer.entryT[i] = t;
                    layer.entryFace[i] = tri.faceReference;
                }
            }
        }
    return layer;
}

std::vector<float> submeshExit(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera,
                               const RaySetupLayer& layer) {
    std::vector<float> exits(layer.entryT.size(), kInfinity);
    for (const BoundaryTriangle& tri : volume::boundaryTriangles(brick)) {
        const volume::PixelRect rect = volume::projectedTriangleRect(camera, layer.width, layer.height, tri.p0, tri.p1, tri.p2);
        for (int32_t y = rect.y0; y <= rect.y1; ++y)
            for (int32_t x = rect.x0; x <= rect.x1; ++x) {
                const size_t i = size_t(y) * layer.width + size_t(x);
                if (!(layer.entryT[i] < kInfinity)) continue;
                const scene::Ray ray = scene::packedCameraRay(camera, x, y);
                float t;  // against the normal: the triangle with its winding reversed
                if (volume::intersectAlongNormal(volume::shearRay(ray.origin, ray.direction), tri.p0, tri.p2, tri.p1, t) &&
                    t > layer.entryT[i])
                    exits[i] = std::min(exits[i], t);
            }
    }
    return exits;
}

std::vector<float> everyNthPixel(std::span<const float> tMin, uint32_t n) {
    std::vector<float> sampled(tMin.size(), kInfinity);
    for (size_t i = 0; i < tMin.size(); i += n) sampled[i] = tMin[i];
    return sampled;
}

float faceEntryT(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera, uint32_t x, uint32_t y,
                 uint32_t faceReference, float tMin) {
    const scene::Ray ray = scene::packedCameraRay(camera, x, y);
    const volume::ShearedRay sheared = volume::shearRay(ray.origin, ray.direction);
    float best = kInfinity;
    for (const BoundaryTriangle& tri : volume::boundaryTriangles(brick)) {
        float t;
        if (tri.faceReference == faceReference && volume::intersectAlongNormal(sheared, tri.p0, tri.p1, tri.p2, t) &&
            t > tMin)
            best = std::min(best, t);
    }
    return best;
}

bool rayHitsBox(const scene::PackedCamera& camera, uint32_t x, uint32_t y, const mesh::Bounds& box, double margin) {
    // The ray in double precision from the packed camera's definition.
    const glm::dvec3 plane = glm::dvec3(camera.corner) + (x + 0.5) * glm::dvec3(camera.pixel_dx) +
                             (y + 0.5) * glm::dvec3(camera.pixel_dy);
    const bool orthographic = camera.eye.w != 0.0f;
    const glm::dvec3 origin = orthographic ? glm::dvec3(camera.eye) + plane : glm::dvec3(camera.eye);
    const glm::dvec3 direction = orthographic ? glm::dvec3(camera.forward) : glm::normalize(plane);
    double tNear = 0.0, tFar = 1e300;
    for (int a = 0; a < 3; ++a) {
        const double lo = box.lo[a] - margin, hi = box.hi[a] + margin;
        if (direction[a] == 0.0) {
            if (origin[a] < lo || origin[a] > hi) return false;
            continue;
        }
        double t0 = (lo - origin[a]) / direction[a], t1 = (hi - origin[a]) / direction[a];
        if (t0 > t1) std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1);
    }
    return tNear <= tFar;
}

}  // namespace facetray::ray_setup_test
