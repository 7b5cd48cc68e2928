// Ray-face intersection as the traversal uses it (exit side only, entry face rejected,
// edge-on faces, non-planar quads, fans behind their bounding sphere) and single rays
// through hand-built meshes, including rays exactly through shared edges and vertices.
#include <bit>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ray_setup/ray_setup_support.h"
#include "tsfsl/test_meshes.h"
#include "unstructured/unstructured_support.h"
#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/tetrahedron_table.h"
#include "volume/unstructured_face_geometry.h"

namespace facetray::unstructured_test {
namespace {

using volume::CellCrossing;
using volume::SamplingMode;

struct Traced {
    volume::LayerRayResult result;
    std::vector<volume::CellSegment> segments;
};

// One ray through the whole-mesh brick from its brute-force entry, constant mode, no opacity;
// in a brick of tetrahedra walked by walkTetrahedron unless told otherwise.
Traced trace(const mesh::bricks::Brick& brick, const scene::Ray& ray,
             const volume::UnstructuredBrickParams& params, bool walkTetrahedra = true) {
    static const scene::Camera camera;
    const FrameSetup setup = makeFrame(camera, rampTransfer(0.0f, 1.0f), 0.05f, volume::MarchMode::EmissionAbsorption, 4);
    const std::vector<volume::VertexValue> values(brick.globalCells.size(), volume::VertexValue(0.5f, 1.0f));
    const Entry entry = bruteForceEntry(brick, ray);
    Traced traced;
    std::vector<uint32_t> table;
    if (walkTetrahedra) table = mesh::tsfsl::tetrahedronTable(brick.tsfsl.words, brick.tsfsl.cellAddress);
    traced.result = volume::traverseRay(setup.frame, setup.table,
                                        {brick.tsfsl.words, brick.tsfsl.vertices, values, params, std::move(table)}, ray,
                                        entry.face, entry.depth, glm::vec4(0.0f), volume::kWholeRay, &traced.segments);
    return traced;
}

Traced trace(const mesh::bricks::Brick& brick, const scene::Ray& ray) {
    return trace(brick, ray, volume::makeUnstructuredBrickParams(brick, {SamplingMode::Constant, 0.0f}));
}

CellCrossing crossFromEntry(const mesh::bricks::Brick& brick, const scene::Ray& ray, const std::vector<volume::VertexValue>& values) {
    const Entry entry = bruteForceEntry(brick, ray);
    EXPECT_NE(entry.face, volume::kNoFace);
    const volume::UnstructuredBrickView view = viewOf(brick, values, {SamplingMode::Constant, 0.0f});
    volume::RecentFaces recent;
    std::fill(std::begin(recent.address), std::end(recent.address), volume::kNoFace);
    recent.add(entry.face & 0xFFFFFFu);
    return volume::crossCell(view, ray, volume::shearRay(ray.origin, ray.direction),
                             {entry.face & 0xFFFFFFu, ((entry.face >> 30) & 1u) != 0u}, std::bit_cast<float>(entry.depth),
                             1e-5f, recent, true);
}

TEST(CellCrossing, TetrahedronExitsThroughTheFarFaceNotTheEntryFace) {
    const mesh::Mesh tet = tsfsl_test::meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{{0, 1, 2, 3}}});
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tet);
    const scene::Ray ray{{0.2f, 0.2f, -1.0f}, {0.0f, 0.0f, 1.0f}};
    const CellCrossing c = crossFromEntry(brick, ray, {volume::VertexValue(0.5f, 1.0f)});
    ASSERT_TRUE(c.closed);
    ASSERT_TRUE(c.exit.found);
    ASSERT_TRUE(c.entry.found);
    EXPECT_NEAR(c.entry.t, 1.0f, 1e-6f);  // z = 0
    EXPECT_NEAR(c.exit.t, 1.6f, 1e-6f);   // x + y + z = 1
    EXPECT_NE(c.exit.address, c.entry.address);
    EXPECT_EQ(c.entry.address, bruteForceEntry(brick, ray).face & 0xFFFFFFu);
}

TEST(CellCrossing, RaysThatLeaveTheMeshGoOnOnlyInsideTheCellBounds) {
    // Two tetrahedra, the second 3 units above the first along z: one brick.
    const mesh::Mesh pair = tsfsl_test::meshFromTets(
        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 3}, {1, 0, 3}, {0, 1, 3}, {0, 0, 4}},
        {{{0, 1, 2, 3}}, {{4, 5, 6, 7}}});
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(pair);
    // Up z it leaves the first through x + y + z = 1 (t = 1.6) with the second ahead.
    const Traced up = trace(brick, {{0.2f, 0.2f, -1.0f}, {0.0f, 0.0f, 1.0f}});
    ASSERT_FALSE(up.segments.empty());
    EXPECT_NEAR(up.segments.back().t1, 1.6f, 1e-6f);
    EXPECT_EQ(up.result.exitDepth, std::bit_cast<uint32_t>(up.segments.back().t1));
    // Down -x it leaves the first through x = 0 (t = 2), where it leaves the cell bounds too.
    const Traced across = trace(brick, {{2.0f, 0.2f, 0.2f}, {-1.0f, 0.0f, 0.0f}});
    ASSERT_FALSE(across.segments.empty());
    EXPECT_NEAR(across.segments.back().t1, 2.0f, 1e-6f);
    EXPECT_EQ(across.result.exitDepth, volume::kNoFurtherLayer);
}

TEST(CellCrossing, RaysThroughSharedEdgesAndVerticesNeverFallThrough) {
    // Axis-aligned rays exactly along grid lines run through vertices, edges and edge-on
    // faces of many cells at once.
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tsfsl_test::hexBlock(3, 3, 3));
    for (float x : {0.0f, 1.0f, 2.0f, 3.0f, 1.5f})
        for (float y : {0.0f, 1.0f, 2.0f, 0.5f}) {
            const scene::Ray ray{{x, y, -2.0f}, {0.0f, 0.0f, 1.0f}};
            const Traced traced = trace(brick, ray);
            ASSERT_FALSE(traced.segments.empty()) << x << ", " << y;
            EXPECT_FALSE(volume::isTraversalFailure(traced.result.exitDepth)) << x << ", " << y;
            EXPECT_NEAR(clippedLength(traced.segments, 0.0, 1e30), 3.0, 1e-5) << x << ", " << y;
            // It leaves the mesh at its far side, z = 3, five units from the origin, on the
            // bounds of the brick's cells: no later layer could find it an entry.
            EXPECT_NEAR(traced.segments.back().t1, 5.0f, 1e-5f) << x << ", " << y;
            EXPECT_EQ(traced.result.exitDepth, volume::kNoFurtherLayer) << x << ", " << y;
        }
    // Diagonal rays through the interior vertices and edges of the tetrahedral split.
    const mesh::bricks::Brick tets = ray_setup_test::wholeMeshBrick(tsfsl_test::tetBlock(2, 2, 2));
    const glm::vec3 d = glm::normalize(glm::vec3(1.0f, 1.0f, 1.0f));
    for (float s : {0.0f, 0.5f, 1.0f}) {
        const scene::Ray ray{glm::vec3(s, 0.0f, 0.0f) - 3.0f * d, d};
        const Traced traced = trace(tets, ray);
        EXPECT_FALSE(volume::isTraversalFailure(traced.result.exitDepth)) << s;
        const auto chord = boxInterval(mesh::Bounds{{0, 0, 0}, {2, 2, 2}}, ray);
        ASSERT_TRUE(chord);
        EXPECT_NEAR(clippedLength(traced.segments, 0.0, 1e30), chord->y - chord->x, 1e-5) << s;
    }
}

// walkTetrahedron against crossCell's four triangle tests: on a regular split (rays through
// its vertices, edges and faces along the lattice's axes and diagonals) and a jittered one,
// the walk crosses the same cells over the same lengths and leaves where crossCell leaves.
TEST(CellCrossing, TetrahedronWalkCrossesWhatTheTriangleTestsCross) {
    for (const double jitter : {0.0, 0.3}) {
        const mesh::Mesh tets = tsfsl_test::tetBlock(4, 4, 4, jitter, 5);
        const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tets);
        ASSERT_TRUE(mesh::tsfsl::everyCellIsTetrahedron(brick.tsfsl.words, brick.tsfsl.cellAddress));
        const volume::UnstructuredBrickParams params =
            volume::makeUnstructuredBrickParams(brick, {SamplingMode::Constant, 0.0f});
        size_t rays = 0, walked = 0;
        for (const glm::vec3 direction : {glm::vec3(0, 0, 1), glm::vec3(1, 1, 1), glm::vec3(1, 2, 3), glm::vec3(-1, 1, 2),
                                          glm::vec3(1, 1, 0.01f), glm::vec3(0, 1, 1)})
            for (float u = 0.0f; u <= 4.0f; u += 0.5f)
                for (float v = 0.0f; v <= 4.0f; v += 0.5f) {
                    const glm::vec3 d = glm::normalize(direction);
                    const scene::Ray ray{glm::vec3(u, v, 0.0f) - 6.0f * d, d};
                    if (bruteForceEntry(brick, ray).face == volume::kNoFace) continue;
                    ++rays;
                    const Traced walk = trace(brick, ray, params);
                    const Traced tested = trace(brick, ray, params, false);
                    const std::string where = std::to_string(jitter) + ": " + std::to_string(u) + ", " + std::to_string(v);
                    ASSERT_FALSE(volume::isTraversalFailure(walk.result.exitDepth)) << where;
                    ASSERT_FALSE(volume::isTraversalFailure(tested.result.exitDepth)) << where;
                    EXPECT_NEAR(walk.segments.back().t1, tested.segments.back().t1, 1e-5f) << where;
                    EXPECT_EQ(walk.result.exitDepth == volume::kNoFurtherLayer,
                              tested.result.exitDepth == volume::kNoFurtherLayer) << where;
                    EXPECT_NEAR(clippedLength(walk.segments, 0.0, 1e30), clippedLength(tested.segments, 0.0, 1e30), 1e-5)
                        << where;
                    walked += walk.segments.size() > 1;
                }
        EXPECT_GT(rays, 300u);
        EXPECT_GT(walked, rays / 2) << "most rays should cross more than one cell";
    }
}

TEST(CellCrossing, FacesSeenEdgeOnAreNotExits) {
    // The ray runs inside the plane of the interior face x = 1 of two cubes and along
    // the boundary faces y = 0.
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tsfsl_test::hexBlock(2, 1, 1));
    for (const scene::Ray& ray : {scene::Ray{{1.0f, 0.5f, -1.0f}, {0, 0, 1}}, scene::Ray{{-1.0f, 0.0f, 0.5f}, {1, 0, 0}}}) {
        const Traced traced = trace(brick, ray);
        EXPECT_FALSE(volume::isTraversalFailure(traced.result.exitDepth));
        ASSERT_FALSE(traced.segments.empty());
        const double expected = ray.direction.z != 0.0f ? 1.0 : 2.0;
        EXPECT_NEAR(clippedLength(traced.segments, 0.0, 1e30), expected, 1e-6);
    }
}

TEST(CellCrossing, NonPlanarQuadIsTwoTrianglesOnEitherDiagonal) {
    // One hexahedron with the corner (1, 1, 1) lifted: its top face is non-planar.
    mesh::Mesh hex = tsfsl_test::hexBlock(1, 1, 1);
    for (glm::dvec3& p : hex.points)
        if (p == glm::dvec3(1, 1, 1)) p.z = 1.6;
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(hex);
    // The top face's two stored triangles, as planes z = f(x, y).
    for (float x = 0.05f; x < 1.0f; x += 0.1f)
        for (float y = 0.05f; y < 1.0f; y += 0.1f) {
            const scene::Ray ray{{x, y, -1.0f}, {0, 0, 1}};
            const CellCrossing c = crossFromEntry(brick, ray, {volume::VertexValue(0.5f, 1.0f)});
            ASSERT_TRUE(c.exit.found) << x << ", " << y;
            const uint32_t header = brick.tsfsl.words[c.exit.address];
            ASSERT_EQ(volume::faceTriangleCount(header), 2u);
            const glm::uvec3 tri = volume::faceTriangle(brick.tsfsl.words, c.exit.address, header, c.exit.triangle);
            const glm::dvec3 a(volume::vertexPosition(brick.tsfsl.vertices, tri.x));
            const glm::dvec3 b(volume::vertexPosition(brick.tsfsl.vertices, tri.y));
            const glm::dvec3 e(volume::vertexPosition(brick.tsfsl.vertices, tri.z));
            const glm::dvec3 n = glm::cross(b - a, e - a);
            const double zOnPlane = a.z - (n.x * (x - a.x) + n.y * (y - a.y)) / n.z;
            EXPECT_NEAR(c.exit.t, zOnPlane + 1.0, 1e-5) << x << ", " << y;
            EXPECT_GT(c.exit.t, 1.99f);
            EXPECT_LT(c.exit.t, 2.61f);
        }
}

TEST(CellCrossing, FanBoundingSphereRejectsFarRaysAndKeepsNearOnes) {
    const glm::vec3 centroid(0.0f, 0.0f, 0.0f);
    EXPECT_FALSE(volume::raySphereMayHit({{0.0f, 1.2f, -5.0f}, {0, 0, 1}}, centroid, 1.0f));
    EXPECT_TRUE(volume::raySphereMayHit({{0.0f, 0.99f, -5.0f}, {0, 0, 1}}, centroid, 1.0f));
    EXPECT_TRUE(volume::raySphereMayHit({{0.0f, 1.0f, -5.0f}, {0, 0, 1}}, centroid, 1.0f));
    // Prisms of a 7-gon: the 7-gon faces are fans; rays beside them skip the fan test yet
    // every ray through the stack still leaves it.
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tsfsl_test::prismStack(7, 3));
    ASSERT_GT(brick.tsfsl.centroidCount, 0u);
    const mesh::Bounds box = mesh::meshBounds(tsfsl_test::prismStack(7, 3));
    int entered = 0;
    for (int i = 0; i < 64; ++i) {
        const glm::vec3 o = glm::vec3(box.center()) + glm::vec3(std::cos(0.7f * i), std::sin(1.3f * i), 0.0f) *
                                                          (0.8f * float(glm::length(box.extent())) / 2.0f * (i % 8) / 8.0f);
        const glm::vec3 d = glm::normalize(glm::vec3(0.3f * std::sin(float(i)), 0.2f * std::cos(float(i)), 1.0f));
        const scene::Ray ray{o - 10.0f * d, d};
        const Traced traced = trace(brick, ray);
        if (traced.segments.empty()) continue;
        ++entered;
        EXPECT_FALSE(volume::isTraversalFailure(traced.result.exitDepth)) << i;
    }
    EXPECT_GT(entered, 16);
}

TEST(CellCrossing, CorruptFaceCyclesEndWithAFailureMarker) {
    mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tsfsl_test::hexBlock(2, 2, 1));
    std::vector<scene::Ray> rays;
    for (float x : {0.3f, 0.7f, 1.3f, 1.7f})
        for (float y : {0.3f, 1.6f}) rays.push_back({{x, y, -1.0f}, {0, 0, 1}});
    for (const scene::Ray& ray : rays) ASSERT_FALSE(volume::isTraversalFailure(trace(brick, ray).result.exitDepth));
    const volume::UnstructuredBrickParams params = volume::makeUnstructuredBrickParams(brick, {SamplingMode::Constant, 0.0f});
    // Every terminator now links to its own sequence's last face: a cycle started at any
    // other face never returns to its start (step limit), one started there sees a single face.
    std::vector<uint32_t>& words = brick.tsfsl.words;
    for (uint32_t cellStart : brick.tsfsl.cellAddress) {
        uint32_t a = cellStart;
        while (!mesh::tsfsl::isLast(words[a])) a = mesh::tsfsl::afterFace(a, words[a]);
        words[mesh::tsfsl::afterFace(a, words[a])] = mesh::tsfsl::encodeTerminator(a, true);
    }
    int stepLimit = 0;
    for (const scene::Ray& ray : rays) {
        const uint32_t exit = trace(brick, ray, params).result.exitDepth;
        EXPECT_TRUE(volume::isTraversalFailure(exit));
        stepLimit += exit == volume::kStepLimitExceeded;
    }
    EXPECT_GT(stepLimit, 0);
}

}  // namespace
}  // namespace facetray::unstructured_test

namespace facetray::unstructured_test {
namespace {

TEST(ProjectedCellSize, ShrinksWithDistanceAndFollowsTheImageResolution) {
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tsfsl_test::hexBlock(2, 2, 2));
    const double diameter = std::sqrt(3.0);
    ASSERT_NEAR(brick.maxCellDiameter, diameter, 1e-9);
    scene::Camera camera;
    camera.focal_point = {1, 1, 1};
    camera.view_angle_deg = 30.0f;
    float previous = std::numeric_limits<float>::infinity();
    for (float distance : {4.0f, 40.0f, 400.0f}) {
        camera.position = {1, 1, 2 + distance};  // the nearest box face lies `distance` away
        const float pixels = volume::projectedCellPixels(brick, camera.packed(100, 100));
        // 100 pixels span 2 tan(15 deg) at distance 1.
        EXPECT_NEAR(pixels, diameter / distance * 100.0 / (2.0 * std::tan(glm::radians(15.0))), 1e-3 * pixels);
        EXPECT_LT(pixels, previous);
        previous = pixels;
    }
    EXPECT_LT(volume::projectedCellPixels(brick, camera.packed(100, 100)), 1.0f);
    camera.position = {1, 1, 1.5f};  // inside the box
    EXPECT_EQ(volume::projectedCellPixels(brick, camera.packed(100, 100)), std::numeric_limits<float>::infinity());
    camera.projection = scene::Projection::Orthographic;
    camera.parallel_scale = 5.0f;
    EXPECT_NEAR(volume::projectedCellPixels(brick, camera.packed(100, 100)), diameter / 0.1, 1e-3);
}

// largestFacePixels bounds what the ray setup loops over: every boundary face's projected
// vertices span no more pixels than it says, from near, far, off axis and orthographic.
TEST(LargestFacePixels, BoundsTheProjectedExtentOfEveryBoundaryFace) {
    const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(tsfsl_test::hexBlock(3, 2, 2));
    const auto& words = brick.tsfsl.words;
    const std::span<const float> vertices(brick.tsfsl.vertices);
    scene::Camera camera;
    camera.focal_point = {1.5f, 1, 1};
    camera.view_angle_deg = 60.0f;
    int unbounded = 0;
    for (const glm::vec3 position : {glm::vec3(1.5f, 1, 4.5f), glm::vec3(8, 6, 9), glm::vec3(-2, 0.5f, 3.2f)})
        for (const scene::Projection projection : {scene::Projection::Perspective, scene::Projection::Orthographic}) {
            camera.position = position;
            camera.projection = projection;
            camera.parallel_scale = 2.0f;
            const scene::PackedCamera packed = camera.packed(200, 160);
            const float bound = volume::largestFacePixels(brick, packed);
            if (!std::isfinite(bound)) {  // the grown box reaches the eye plane: no bound claimed
                ++unbounded;
                continue;
            }
            // Pixel coordinates of a point: where the ray from the eye (or along forward) meets
            // the image plane, in pixel_dx and pixel_dy steps from the corner.
            const glm::vec3 dx(packed.pixel_dx), dy(packed.pixel_dy), corner(packed.corner), eye(packed.eye);
            const glm::vec3 forward(packed.forward);
            const auto pixelOf = [&](glm::vec3 p) {
                glm::vec3 onPlane;
                if (packed.eye.w != 0.0f) onPlane = p - glm::dot(p - eye, forward) * forward;
                else onPlane = eye + (p - eye) / glm::dot(p - eye, forward);
                const glm::vec3 d = onPlane - (packed.eye.w != 0.0f ? corner - glm::dot(corner - eye, forward) * forward : corner);
                return glm::vec2(glm::dot(d, dx) / glm::dot(dx, dx), glm::dot(d, dy) / glm::dot(dy, dy));
            };
            float largest = 0.0f;
            for (uint32_t entry : brick.boundaryFaces) {
                const uint32_t address = entry & mesh::tsfsl::kLinkMask;
                const uint32_t header = words[address];
                glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
                for (uint32_t i = 0; i < volume::faceTriangleCount(header); ++i) {
                    const glm::uvec3 tri = volume::faceTriangle(words, address, header, i);
                    for (uint32_t v : {tri.x, tri.y, tri.z}) {
                        const glm::vec2 q = pixelOf(volume::vertexPosition(vertices, v));
                        lo = glm::min(lo, q);
                        hi = glm::max(hi, q);
                    }
                }
                largest = std::max({largest, hi.x - lo.x, hi.y - lo.y});
            }
            EXPECT_GT(largest, 1.0f);
            EXPECT_LE(largest, bound) << position.x << " " << position.y << " " << position.z;
        }
    EXPECT_LE(unbounded, 1);
}

}  // namespace
}  // namespace facetray::unstructured_test
