// The CPU ray setup (engine/volume/ray_setup_reference.h) against brute force, analytic
// entries, depth layers through a non-convex block, and watertightness on shared edges.
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "ray_setup/ray_setup_support.h"
#include "tsfsl/test_meshes.h"
#include "volume/ray_face_intersection.h"
#include "volume/ray_setup_reference.h"

namespace facetray::ray_setup_test {
namespace {

using mesh::Bounds;
using mesh::Mesh;
using mesh::bricks::Brick;
using scene::Projection;
using volume::kNoFaceReference;
using volume::RaySetupLayer;
using volume::referenceRaySetup;

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr uint32_t N = kImageSize;

std::vector<float> startAtZero() { return std::vector<float>(size_t(N) * N, 0.0f); }

size_t entryCount(const RaySetupLayer& layer) {
    size_t n = 0;
    for (uint32_t f : layer.entryFace) n += f != kNoFaceReference;
    return n;
}

void expectSameLayer(const RaySetupLayer& actual, const RaySetupLayer& expected) {
    size_t differences = 0;
    for (size_t i = 0; i < expected.entryFace.size(); ++i)
        if (actual.entryFace[i] != expected.entryFace[i] ||
            std::bit_cast<uint32_t>(actual.entryT[i]) != std::bit_cast<uint32_t>(expected.entryT[i])) {
            if (++differences <= 5)
                ADD_FAILURE() << "pixel " << i % N << "," << i / N << ": face " << actual.entryFace[i] << " t "
                              << actual.entryT[i] << ", expected face " << expected.entryFace[i] << " t "
                              << expected.entryT[i];
        }
    EXPECT_EQ(differences, 0u);
}

// Layers until every ray has left the brick's submesh for good; each must equal brute force
// (on every sampleStride-th pixel). Returns the number of pixels with an entry per layer.
std::vector<size_t> expectLayersMatchBruteForce(const Brick& brick, const scene::PackedCamera& camera,
                                                uint32_t sampleStride = 1) {
    std::vector<size_t> counts;
    std::vector<float> tMin = startAtZero();
    for (int layerIndex = 0; layerIndex < 16; ++layerIndex) {
        const RaySetupLayer layer = referenceRaySetup(brick, camera, N, N, tMin);
        const std::vector<float> sampled = everyNthPixel(tMin, sampleStride);
        expectSameLayer(referenceRaySetup(brick, camera, N, N, sampled), bruteForceRaySetup(brick, camera, N, N, sampled));
        const size_t entries = entryCount(layer);
        if (entries == 0) break;
        counts.push_back(entries);
        tMin = submeshExit(brick, camera, layer);
        for (size_t i = 0; i < tMin.size(); ++i)
            if (layer.entryT[i] < kInfinity) {
                EXPECT_LT(tMin[i], kInfinity) << "a ray entered but never left";
            }
    }
    return counts;
}

Bounds boundsOf(const Mesh& m) { return mesh::meshBounds(m); }

// The world position of every entry the layer found.
std::vector<glm::vec3> entryPoints(const RaySetupLayer& layer, const scene::PackedCamera& camera) {
    std::vector<glm::vec3> points;
    for (uint32_t y = 0; y < layer.height; ++y)
        for (uint32_t x = 0; x < layer.width; ++x) {
            const float t = layer.entryT[y * layer.width + x];
            if (!(t < kInfinity)) continue;
            const scene::Ray ray = scene::packedCameraRay(camera, x, y);
            points.push_back(ray.origin + t * ray.direction);
        }
    return points;
}

TEST(RaySetupReference, SingleTetrahedronEntersOnItsSurface) {
    const Mesh tet = tsfsl_test::meshFromTets({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}});
    const Brick brick = wholeMeshBrick(tet);
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
        const scene::PackedCamera camera = viewOf(boundsOf(tet), {-1.0f, -0.7f, -0.4f}, p).packed(N, N);
        const std::vector<size_t> counts = expectLayersMatchBruteForce(brick, camera);
        ASSERT_EQ(counts.size(), 1u) << "a convex cell is entered once";
        EXPECT_GT(counts[0], 300u);
        const RaySetupLayer layer = referenceRaySetup(brick, camera, N, N, startAtZero());
        for (const glm::vec3& q : entryPoints(layer, camera)) {
            // On the surface of the tetrahedron x, y, z >= 0, x + y + z <= 1.
            EXPECT_GE(std::min({q.x, q.y, q.z}), -1e-5f);
            EXPECT_LE(q.x + q.y + q.z, 1.0f + 1e-5f);
            EXPECT_LT(std::min({q.x, q.y, q.z, 1.0f - q.x - q.y - q.z}), 1e-5f);
        }
    }
}

TEST(RaySetupReference, HexBlockHeadOnEntersAtTheFrontPlane) {
    const Mesh block = tsfsl_test::hexBlock(3, 2, 2, 0.2);  // interior points jittered, box faces planar
    const Brick brick = wholeMeshBrick(block);
    scene::Camera camera = viewOf(boundsOf(block), {0, 0, -1}, Projection::Orthographic);
    const scene::PackedCamera packed = camera.packed(N, N);
    const RaySetupLayer layer = referenceRaySetup(brick, packed, N, N, startAtZero());
    size_t inside = 0;
    for (uint32_t y = 0; y < N; ++y)
        for (uint32_t x = 0; x < N; ++x) {
            const bool covered = rayHitsBox(packed, x, y, boundsOf(block), -1e-4);
            const float t = layer.entryT[y * N + x];
            if (!covered) continue;
            ++inside;
            ASSERT_LT(t, kInfinity) << "pixel " << x << "," << y;
            EXPECT_NEAR(t, camera.position.z - 2.0f, 1e-5f);
        }
    EXPECT_GT(inside, 1000u);
    EXPECT_EQ(expectLayersMatchBruteForce(brick, packed).size(), 1u);
}

TEST(RaySetupReference, RaysThroughTheNotchOfAnLEnterTwice) {
    const Mesh l = lShapedBlock();
    const Brick brick = wholeMeshBrick(l);
    // Down the diagonal x - y: lines x + y = c with 4 < c < 6 cross the upper arm, the
    // notch, then the right arm.
    scene::Camera camera = viewOf(boundsOf(l), {1, -1, 0}, Projection::Orthographic);
    const scene::PackedCamera packed = camera.packed(N, N);
    const std::vector<size_t> counts = expectLayersMatchBruteForce(brick, packed);
    ASSERT_EQ(counts.size(), 2u);
    EXPECT_GT(counts[1], 100u);

    const RaySetupLayer first = referenceRaySetup(brick, packed, N, N, startAtZero());
    const std::vector<float> exits = submeshExit(brick, packed, first);
    const RaySetupLayer second = referenceRaySetup(brick, packed, N, N, exits);
    size_t checked = 0;
    for (uint32_t y = 0; y < N; ++y)
        for (uint32_t x = 0; x < N; ++x) {
            const size_t i = size_t(y) * N + x;
            const scene::Ray ray = scene::packedCameraRay(packed, x, y);
            const float c = ray.origin.x + ray.origin.y;  // constant along the ray
            if (c < 4.01f || c > 5.99f || ray.origin.z < 0.01f || ray.origin.z > 0.99f) {
                if (c < 3.99f || c > 6.01f) {
                    EXPECT_EQ(second.entryFace[i], kNoFaceReference);
                }
                continue;
            }
            ++checked;
            // First entry on the top face y = 4 of the upper arm, exit at x = 2 into the notch,
            // second entry on the top face y = 2 of the right arm.
            const glm::vec3 entry1 = ray.origin + first.entryT[i] * ray.direction;
            const glm::vec3 exit1 = ray.origin + exits[i] * ray.direction;
            const glm::vec3 entry2 = ray.origin + second.entryT[i] * ray.direction;
            EXPECT_NEAR(entry1.y, 4.0f, 1e-4f);
            EXPECT_NEAR(exit1.x, 2.0f, 1e-4f);
            EXPECT_NEAR(entry2.y, 2.0f, 1e-4f);
            EXPECT_GT(entry2.x, 2.0f);
        }
    EXPECT_GT(checked, 100u);
}

TEST(RaySetupReference, AnEyeInsideTheMeshSeesTheNextPartBehindTheNotch) {
    const Mesh l = lShapedBlock();
    const Brick brick = wholeMeshBrick(l);
    const scene::PackedCamera camera = eyeInsideTheL().packed(N, N);
    // The first layer starts inside the upper arm: its entries are the right arm's faces.
    const std::vector<size_t> counts = expectLayersMatchBruteForce(brick, camera);
    ASSERT_FALSE(counts.empty());
    EXPECT_GT(counts[0], 100u);  // the slab z in [0, 1] is a band across the wide view
    const RaySetupLayer layer = referenceRaySetup(brick, camera, N, N, startAtZero());
    for (const glm::vec3& q : entryPoints(layer, camera)) EXPECT_GT(q.x, 2.0f - 1e-4f) << "entries lie on the right arm";
}

// Watertightness: a convex box seen head-on with pixel centres exactly on its grid lines
// (every ray along a shared edge or through a shared vertex), and from a diagonal.
TEST(RaySetupReference, NoPixelInsideAConvexSilhouetteMissesItsEntry) {
    const Mesh block = tsfsl_test::hexBlock(4, 4, 4);
    const Brick brick = wholeMeshBrick(block);
    const scene::PackedCamera exact = gridAlignedHeadOn().packed(N, N);
    ASSERT_EQ(scene::packedCameraRay(exact, 16, 48).origin.x, 0.0f);
    ASSERT_EQ(scene::packedCameraRay(exact, 16, 48).origin.y, 0.0f);
    const scene::PackedCamera views[] = {
        exact, viewOf(boundsOf(block), {-1, -2, -3}, Projection::Orthographic).packed(N, N),
        viewOf(boundsOf(block), {0.3f, -1, -0.2f}, Projection::Perspective).packed(N, N)};
    for (const scene::PackedCamera& camera : views) {
        const RaySetupLayer layer = referenceRaySetup(brick, camera, N, N, startAtZero());
        size_t covered = 0;
        for (uint32_t y = 0; y < N; ++y)
            for (uint32_t x = 0; x < N; ++x) {
                const bool entry = layer.entryFace[y * N + x] != kNoFaceReference;
                // Closed box for the exact view (edges on the silhouette count), shrunk a little otherwise.
                const double margin = &camera == &views[0] ? 0.0 : -1e-4;
                if (rayHitsBox(camera, x, y, boundsOf(block), margin)) {
                    ++covered;
                    EXPECT_TRUE(entry) << "ray " << x << "," << y << " fell through";
                }
                if (!rayHitsBox(camera, x, y, boundsOf(block), 1e-4)) {
                    EXPECT_FALSE(entry) << x << "," << y;
                }
            }
        EXPECT_GT(covered, 800u);
    }
    // Head-on: the closed square [0, 4]^2 covers pixel centres 16..48 in both directions.
    const RaySetupLayer layer = referenceRaySetup(brick, exact, N, N, startAtZero());
    size_t entries = entryCount(layer);
    EXPECT_EQ(entries, 33u * 33u);
}

struct MeshCase {
    const char* name;
    const char* source;  // generator spec, or "hotRoomDual"
    uint32_t maxCellsPerBrick;
    uint32_t sampleStride;  // brute force on every n-th pixel
};

class BrickMeshes : public ::testing::TestWithParam<MeshCase> {};

TEST_P(BrickMeshes, EveryBrickAndLayerMatchesBruteForce) {
    const Mesh m = loadTestMesh(GetParam().source);
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(m, GetParam().maxCellsPerBrick);
    ASSERT_GT(bricked.bricks.size(), 1u);
    const glm::vec3 directions[] = {{-0.6f, -1.0f, -0.45f}, {0.8f, 0.3f, -0.5f}};
    // Two bricks (first and last) per camera keep the brute force short.
    for (size_t b : {size_t(0), bricked.bricks.size() - 1}) {
        const Brick& brick = bricked.bricks[b];
        for (int v = 0; v < 2; ++v) {
            const Projection p = v == 0 ? Projection::Perspective : Projection::Orthographic;
            const scene::PackedCamera camera = viewOf(mesh::meshBounds(m), directions[v], p).packed(N, N);
            SCOPED_TRACE("brick " + std::to_string(b) + (v == 0 ? " perspective" : " orthographic"));
            const std::vector<size_t> counts = expectLayersMatchBruteForce(brick, camera, GetParam().sampleStride);
            ASSERT_FALSE(counts.empty());
            EXPECT_GT(counts[0], 50u);
        }
        // The eye in the middle of the mesh: the other bricks' faces cross its eye plane.
        SCOPED_TRACE("brick " + std::to_string(b) + " from inside");
        expectLayersMatchBruteForce(brick, eyeInside(m).packed(N, N), GetParam().sampleStride);
    }
}

INSTANTIATE_TEST_SUITE_P(Meshes, BrickMeshes,
                         ::testing::Values(MeshCase{"hexbox", "gen:hexbox?nx=10&ny=8&nz=6", 120, 1},
                                           MeshCase{"poly", "gen:poly?cells=400", 100, 3},
                                           MeshCase{"hotRoomDual", "hotRoomDual", 3000, 17}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RaySetupReference, TriangleRectanglesHoldEveryPixelThatSeesThemAcrossTheEyePlane) {
    scene::Camera camera;
    camera.position = {0, 0, 0};
    camera.focal_point = {0, 0, -1};
    camera.view_angle_deg = 60.0f;
    const scene::PackedCamera packed = camera.packed(N, N);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f);
    size_t crossing = 0, tight = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const glm::vec3 p0(coordinate(rng), coordinate(rng), coordinate(rng));
        const glm::vec3 p1(coordinate(rng), coordinate(rng), coordinate(rng));
        const glm::vec3 p2(coordinate(rng), coordinate(rng), coordinate(rng));
        const volume::PixelRect rect = volume::projectedTriangleRect(packed, N, N, p0, p1, p2);
        const bool crosses = std::min({p0.z, p1.z, p2.z}) < 0.0f && std::max({p0.z, p1.z, p2.z}) > 0.0f;
        crossing += crosses;
        tight += crosses && !rect.empty() && (rect.x1 - rect.x0 + 1) * (rect.y1 - rect.y0 + 1) < int32_t(N * N / 2);
        for (uint32_t y = 0; y < N; ++y)
            for (uint32_t x = 0; x < N; ++x) {
                const scene::Ray ray = scene::packedCameraRay(packed, x, y);
                const volume::ShearedRay sheared = volume::shearRay(ray.origin, ray.direction);
                float t;
                const bool hit = volume::intersectAlongNormal(sheared, p0, p1, p2, t) ||
                                 volume::intersectAlongNormal(sheared, p0, p2, p1, t);
                if (hit && t > 0.0f) {
                    EXPECT_TRUE(int32_t(x) >= rect.x0 && int32_t(x) <= rect.x1 && int32_t(y) >= rect.y0 &&
                                int32_t(y) <= rect.y1)
                        << "trial " << trial << " pixel " << x << "," << y;
                }
            }
    }
    EXPECT_GT(crossing, 50u);
    EXPECT_GT(tight, 10u) << "clipping to the frustum keeps triangles across the eye plane small";
}

TEST(RaySetupReference, BoxRectangleHoldsEveryPixelThatSeesTheBox) {
    const Bounds box{{0.2, 0.1, -0.3}, {0.9, 0.5, 0.4}};
    for (Projection p : {Projection::Perspective, Projection::Orthographic}) {
        Bounds wider = box;
        wider.extend({2.0, 2.0, 2.0});
        const scene::PackedCamera camera = viewOf(wider, {-1.0f, -0.3f, -0.6f}, p).packed(N, N);
        const volume::PixelRect rect = volume::projectedBoxRect(camera, N, N, box);
        ASSERT_FALSE(rect.empty());
        size_t seen = 0;
        for (uint32_t y = 0; y < N; ++y)
            for (uint32_t x = 0; x < N; ++x)
                if (rayHitsBox(camera, x, y, box, 0.0)) {
                    ++seen;
                    EXPECT_TRUE(int32_t(x) >= rect.x0 && int32_t(x) <= rect.x1 && int32_t(y) >= rect.y0 &&
                                int32_t(y) <= rect.y1);
                }
        EXPECT_GT(seen, 20u);
        EXPECT_LT(size_t(rect.x1 - rect.x0 + 1) * size_t(rect.y1 - rect.y0 + 1), size_t(N) * N / 2);
    }
    // Perspective: behind the eye nothing, straddling the eye plane the whole image.
    scene::Camera camera;
    camera.position = {0, 0, 0};
    camera.focal_point = {0, 0, -1};
    const scene::PackedCamera packed = camera.packed(N, N);
    EXPECT_TRUE(volume::projectedBoxRect(packed, N, N, Bounds{{-1, -1, 1}, {1, 1, 2}}).empty());
    const volume::PixelRect whole = volume::projectedBoxRect(packed, N, N, Bounds{{-1, -1, -1}, {1, 1, 1}});
    EXPECT_EQ(whole.x0, 0);
    EXPECT_EQ(whole.y0, 0);
    EXPECT_EQ(whole.x1, int32_t(N) - 1);
    EXPECT_EQ(whole.y1, int32_t(N) - 1);
}

TEST(RaySetupReference, BadInputThrowsNamingWhatIsWrong) {
    Brick brick = wholeMeshBrick(tsfsl_test::hexBlock(1, 1, 1));
    const scene::PackedCamera camera = viewOf(Bounds{{0, 0, 0}, {1, 1, 1}}, {0, 0, -1}, Projection::Perspective).packed(N, N);
    const std::vector<float> tooFew(10, 0.0f);
    EXPECT_THROW(referenceRaySetup(brick, camera, N, N, tooFew), std::invalid_argument);
    brick.boundaryFaces.push_back(uint32_t(brick.tsfsl.words.size()) | volume::kFaceReferenceFlagBit);
    try {
        referenceRaySetup(brick, camera, N, N, startAtZero());
        ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("boundary entry 6"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace facetray::ray_setup_test
