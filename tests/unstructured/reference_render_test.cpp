// The C++ reference renderer on generated meshes and hotRoomDual: every ray that enters
// leaves, segment lengths add up to the chord of the (box-shaped) domain, constant fields
// give 1 - (1 - a)^(L / u), and a linear point field on convex cells gives the closed-form
// emission-absorption integral in every point-data mode.
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "mesh/generators/generate.h"
#include "ray_setup/ray_setup_support.h"
#include "tsfsl/test_meshes.h"
#include "unstructured/unstructured_support.h"
#include "volume/ray_setup_reference.h"
#include "volume/unstructured_reference.h"

namespace facetray::unstructured_test {
namespace {

using volume::SamplingMode;
constexpr uint32_t kSize = 32;

struct NamedMesh {
    const char* name;
    const mesh::Mesh* mesh;
};

const mesh::Mesh& generated(const char* spec) {
    static std::map<std::string, mesh::Mesh> meshes;
    auto it = meshes.find(spec);
    if (it == meshes.end()) it = meshes.emplace(spec, mesh::generateMesh(spec)).first;
    return it->second;
}

std::vector<NamedMesh> boxMeshes() {
    return {{"hexbox", &generated("gen:hexbox?nx=6&ny=5&nz=4")},
            {"mixed", &generated("gen:mixed?nx=5&ny=5&nz=5")},
            {"poly", &generated("gen:poly?cells=1500")},
            {"hotRoomDual", &hotRoomDual()}};
}

const glm::vec3 kViews[] = {{0.3f, -1.0f, -0.45f}, {-0.7f, 0.25f, 0.6f}};

// Every pixel through one brick, layer by layer as the renderer does: the summed clipped
// segment lengths, and whether any ray failed.
TEST(ReferenceTraversal, SegmentsAddUpToTheChordOfTheBoxShapedDomain) {
    for (const NamedMesh& m : boxMeshes()) {
        const mesh::bricks::Brick brick = ray_setup_test::wholeMeshBrick(*m.mesh);
        const mesh::Bounds box = mesh::meshBounds(*m.mesh);
        const std::vector<volume::VertexValue> values(brick.globalCells.size(), volume::VertexValue(0.5f, 1.0f));
        const volume::UnstructuredBrickView view = viewOf(brick, values, {SamplingMode::Constant, 0.0f});
        for (const glm::vec3& direction : kViews)
            for (scene::Projection projection : {scene::Projection::Orthographic, scene::Projection::Perspective}) {
                const scene::Camera camera = ray_setup_test::viewOf(box, direction, projection);
                const FrameSetup setup = makeFrame(camera, rampTransfer(0.0f, 1.0f), 0.05f,
                                                   volume::MarchMode::EmissionAbsorption, kSize);
                std::vector<double> length(kSize * kSize, 0.0);
                std::vector<float> tMin(kSize * kSize, 0.0f);
                uint32_t entered = 0, layers = 0;
                for (bool more = true; more && layers < 4; ++layers) {
                    const volume::RaySetupLayer layer =
                        volume::referenceRaySetup(brick, setup.frame.camera, kSize, kSize, tMin);
                    more = false;
                    for (uint32_t i = 0; i < kSize * kSize; ++i) {
                        const scene::Ray ray = scene::packedCameraRay(setup.frame.camera, i % kSize, i / kSize);
                        std::vector<volume::CellSegment> segments;
                        const volume::LayerRayResult r = volume::traverseRay(
                            setup.frame, setup.table, view, ray, layer.entryFace[i],
                            std::bit_cast<uint32_t>(layer.entryT[i]), glm::vec4(0.0f), volume::kWholeRay, &segments);
                        ASSERT_FALSE(volume::isTraversalFailure(r.exitDepth))
                            << m.name << " pixel " << i << " layer " << layers;
                        if (layer.entryFace[i] != volume::kNoFace) ++entered;
                        length[i] += clippedLength(segments, 0.0, 1e30);
                        const bool next = r.exitDepth != volume::kNoFurtherLayer;
                        tMin[i] = next ? std::bit_cast<float>(r.exitDepth) : std::numeric_limits<float>::infinity();
                        more = more || next;
                    }
                }
                EXPECT_GT(entered, kSize * kSize / 4) << m.name;
                double worst = 0.0;
                for (uint32_t i = 0; i < kSize * kSize; ++i) {
                    const scene::Ray ray = scene::packedCameraRay(setup.frame.camera, i % kSize, i / kSize);
                    const auto chord = boxInterval(box, ray);
                    const double expected = chord ? chord->y - chord->x : 0.0;
                    worst = std::max(worst, std::abs(length[i] - expected));
                }
                EXPECT_LT(worst, 2e-4 * glm::length(box.extent())) << m.name;
            }
    }
}

// Closed form of a constant field over several bricks: alpha = 1 - (1 - a)^(L / u).
TEST(ReferenceRenderer, ConstantFieldGivesTheClosedFormOverBricksAndLayers) {
    for (const NamedMesh& m : boxMeshes()) {
        const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(*m.mesh, m.mesh->cellCount / 3 + 1);
        ASSERT_GE(bricked.bricks.size(), 3u) << m.name;
        const mesh::Bounds box = mesh::meshBounds(*m.mesh);
        const float a = 0.4f, u = float(glm::length(box.extent())) / 3.0f;
        const std::vector<float> field(m.mesh->cellCount, 0.6f);
        const auto values = volume::gatherBrickValues(bricked, field, mesh::FieldLocation::Cell);
        for (scene::Projection projection : {scene::Projection::Orthographic, scene::Projection::Perspective}) {
            const scene::Camera camera = ray_setup_test::viewOf(box, kViews[0], projection);
            const FrameSetup setup = makeFrame(camera, rampTransfer(a, u), 0.01f * u, volume::MarchMode::EmissionAbsorption, kSize);
            const volume::UnstructuredReferenceResult result = volume::renderUnstructuredReference(
                bricked, values, setup.frame, setup.table, {SamplingMode::Constant, 0.0f}, 8, 2);
            double worst = 0.0;
            for (uint32_t i = 0; i < kSize * kSize; ++i) {
                const auto chord = boxInterval(box, scene::packedCameraRay(setup.frame.camera, i % kSize, i / kSize));
                const double expected = chord ? 1.0 - std::pow(1.0 - a, (chord->y - chord->x) / u) : 0.0;
                const glm::vec4 acc = result.accumulation.pixels[i];
                worst = std::max({worst, std::abs(acc.a - expected), std::abs(acc.r - 0.6 * expected)});
            }
            EXPECT_LT(worst, 1e-4) << m.name;
        }
    }
}

// Five tetrahedra one above the other, a unit apart, seen from above: a ray through their
// common footprint (x, y > 0, x + y < 1) crosses each in a depth layer of its own, so that
// two layers leave it to meet the third, and five leave nothing.
TEST(ReferenceRenderer, CountsTheRaysTheLayerLimitCutShort) {
    std::vector<glm::dvec3> points;
    std::vector<std::array<uint32_t, 4>> tets;
    for (uint32_t c = 0; c < 5; ++c) {
        const double z = 2.0 * c;
        for (const glm::dvec3& p : {glm::dvec3(0, 0, z), glm::dvec3(1, 0, z), glm::dvec3(0, 1, z), glm::dvec3(0, 0, z + 1)})
            points.push_back(p);
        tets.push_back({4 * c, 4 * c + 1, 4 * c + 2, 4 * c + 3});
    }
    const mesh::Mesh stack = tsfsl_test::meshFromTets(points, tets);
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(stack);
    const auto values = volume::gatherBrickValues(bricked, std::vector<float>(stack.cellCount, 0.5f),
                                                  mesh::FieldLocation::Cell);
    scene::Camera camera;
    camera.position = {0.4f, 0.4f, 20.0f};
    camera.focal_point = {0.4f, 0.4f, 0.0f};
    camera.projection = scene::Projection::Orthographic;
    camera.parallel_scale = 0.7f;
    const FrameSetup setup = makeFrame(camera, rampTransfer(0.05f, 1.0f), 0.05f, volume::MarchMode::EmissionAbsorption, kSize);
    // The pixels whose rays lie inside the footprint, counted with and without a margin.
    uint32_t inside = 0, nearEdges = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::vec3 o = scene::packedCameraRay(setup.frame.camera, x, y).origin;
            const float margin = std::min({o.x, o.y, 1.0f - o.x - o.y});
            inside += margin > 1e-3f;
            nearEdges += std::abs(margin) <= 1e-3f;
        }
    ASSERT_GT(inside, kSize * kSize / 8) << "the footprint must cover pixels";
    const auto past = [&](uint32_t layers) {
        return volume::renderUnstructuredReference(bricked, values, setup.frame, setup.table,
                                                   {SamplingMode::Constant, 0.0f}, layers, 2)
            .raysPastLastLayer;
    };
    const uint32_t afterTwo = past(2);
    EXPECT_GE(afterTwo, inside);
    EXPECT_LE(afterTwo, inside + nearEdges);
    EXPECT_EQ(past(5), 0u);
}

// A linear point field s(p) = s0 + grad . p on convex cells, colour = s, constant opacity:
// I = s_in (1 - e^{-kL}) + g ((1 - e^{-kL}) / k - L e^{-kL}), k = -ln(1 - a) / u, g = grad . d.
TEST(ReferenceRenderer, LinearFieldOnConvexCellsMatchesTheClosedFormIntegral) {
    const glm::dvec3 grad(0.05, 0.035, 0.04);
    const double offset = 0.08;
    const mesh::Mesh tets = tsfsl_test::tetBlock(4, 3, 3);
    const NamedMesh meshes[] = {{"tets", &tets}, {"hexbox", &generated("gen:hexbox?nx=5&ny=4&nz=4&sx=4&sy=3&sz=3")}};
    for (const NamedMesh& m : meshes) {
        std::vector<float> field;
        for (const glm::dvec3& p : m.mesh->points) field.push_back(float(offset + glm::dot(grad, p)));
        const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(*m.mesh, m.mesh->cellCount / 2 + 1);
        const auto values = volume::gatherBrickValues(bricked, field, mesh::FieldLocation::Point);
        const mesh::Bounds box = mesh::meshBounds(*m.mesh);
        const double a = 0.3, u = 1.0, k = -std::log(1.0 - a) / u;
        for (SamplingMode mode : {SamplingMode::Linear, SamplingMode::MeanValue, SamplingMode::Adaptive})
            for (scene::Projection projection : {scene::Projection::Orthographic, scene::Projection::Perspective}) {
                const scene::Camera camera = ray_setup_test::viewOf(box, kViews[1], projection);
                const FrameSetup setup = makeFrame(camera, rampTransfer(float(a), float(u)), 0.02f,
                                                   volume::MarchMode::EmissionAbsorption, kSize);
                const volume::UnstructuredReferenceResult result =
                    volume::renderUnstructuredReference(bricked, values, setup.frame, setup.table, {mode, 0.5f}, 8, 2);
                double worst = 0.0;
                uint32_t covered = 0;
                for (uint32_t i = 0; i < kSize * kSize; ++i) {
                    const scene::Ray ray = scene::packedCameraRay(setup.frame.camera, i % kSize, i / kSize);
                    const auto chord = boxInterval(box, ray);
                    double expected = 0.0;
                    if (chord) {
                        const double L = chord->y - chord->x, e = std::exp(-k * L);
                        const double sIn = offset + glm::dot(grad, glm::dvec3(ray.origin) + chord->x * glm::dvec3(ray.direction));
                        const double g = glm::dot(grad, glm::dvec3(ray.direction));
                        expected = sIn * (1.0 - e) + g * ((1.0 - e) / k - L * e);
                        ++covered;
                    }
                    worst = std::max(worst, std::abs(result.accumulation.pixels[i].r - expected));
                }
                EXPECT_GT(covered, kSize * kSize / 3);
                EXPECT_LT(worst, 2e-4) << m.name << " mode " << int(mode);
            }
    }
}

TEST(ReferenceRenderer, MaximumIntensityIsTheLargestSampleAlongTheRay) {
    const mesh::Mesh& poly = generated("gen:poly?cells=1500");
    const glm::dvec3 grad(0.6, 0.2, -0.3);
    std::vector<float> field;
    for (const glm::dvec3& p : poly.points) field.push_back(float(0.3 + glm::dot(grad, p)));
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(poly, 600);
    const auto values = volume::gatherBrickValues(bricked, field, mesh::FieldLocation::Point);
    const mesh::Bounds box = mesh::meshBounds(poly);
    const scene::Camera camera = ray_setup_test::viewOf(box, kViews[0], scene::Projection::Perspective);
    const float step = 0.01f;
    const FrameSetup setup = makeFrame(camera, rampTransfer(0.5f, 1.0f), step, volume::MarchMode::MaximumIntensity, kSize);
    const auto result = volume::renderUnstructuredReference(bricked, values, setup.frame, setup.table,
                                                            {SamplingMode::Linear, 0.0f}, 8, 2);
    for (uint32_t i = 0; i < kSize * kSize; ++i) {
        const scene::Ray ray = scene::packedCameraRay(setup.frame.camera, i % kSize, i / kSize);
        const auto chord = boxInterval(box, ray);
        if (!chord || chord->y - chord->x < 4 * step) continue;
        double largest = 0.0;
        for (double t : {chord->x, chord->y})
            largest = std::max(largest, 0.3 + glm::dot(grad, glm::dvec3(ray.origin) + t * glm::dvec3(ray.direction)));
        // Sub-step midpoints lie within half a step of the ends; the point field interpolates
        // the linear field exactly on the planar box faces and linearly inside.
        EXPECT_NEAR(result.accumulation.pixels[i].r, std::clamp(largest, 0.0, 1.0), step * glm::length(grad) + 1e-3) << i;
        EXPECT_EQ(result.accumulation.pixels[i].a, 1.0f);
    }
}

TEST(ReferenceRenderer, ResultDoesNotDependOnTheThreadCount) {
    const mesh::Mesh& poly = generated("gen:poly?cells=1500");
    std::vector<float> field;
    for (const glm::dvec3& p : poly.points) field.push_back(float(0.5 + 0.5 * std::sin(7.0 * p.x) * std::cos(5.0 * p.z)));
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(poly, 600);
    const auto values = volume::gatherBrickValues(bricked, field, mesh::FieldLocation::Point);
    const scene::Camera camera = ray_setup_test::viewOf(mesh::meshBounds(poly), kViews[1], scene::Projection::Perspective);
    const FrameSetup setup = makeFrame(camera, rampTransfer(0.6f, 0.2f), 0.01f, volume::MarchMode::EmissionAbsorption, kSize, 0.01f);
    const auto one = volume::renderUnstructuredReference(bricked, values, setup.frame, setup.table, {SamplingMode::MeanValue, 0.0f}, 8, 1);
    const auto three = volume::renderUnstructuredReference(bricked, values, setup.frame, setup.table, {SamplingMode::MeanValue, 0.0f}, 8, 3);
    EXPECT_EQ(one.accumulation.pixels, three.accumulation.pixels);
    EXPECT_EQ(one.layers, three.layers);
}

TEST(ReferenceRenderer, RejectsValueArraysThatDoNotFitTheBricks) {
    const mesh::Mesh& hex = generated("gen:hexbox?nx=6&ny=5&nz=4");
    const mesh::bricks::BrickedMesh bricked = mesh::bricks::buildBricks(hex, 60);
    const std::vector<float> pointField(hex.points.size(), 0.5f);
    const auto values = volume::gatherBrickValues(bricked, pointField, mesh::FieldLocation::Point);
    const scene::Camera camera = ray_setup_test::viewOf(mesh::meshBounds(hex), kViews[0], scene::Projection::Perspective);
    const FrameSetup setup = makeFrame(camera, rampTransfer(0.5f, 1.0f), 0.01f, volume::MarchMode::EmissionAbsorption, 8);
    EXPECT_THROW(volume::renderUnstructuredReference(bricked, values, setup.frame, setup.table, {SamplingMode::Constant, 0.0f}, 4),
                 std::invalid_argument);
    EXPECT_THROW(volume::gatherBrickValues(bricked.bricks[0], std::vector<float>(3, 0.0f), mesh::FieldLocation::Cell),
                 std::invalid_argument);
}

}  // namespace
}  // namespace facetray::unstructured_test
