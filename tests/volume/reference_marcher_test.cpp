#include <gtest/gtest.h>

#include <cmath>

#include "volume/procedural_fields.h"
#include "volume/reference_marcher.h"

using namespace facetray::volume;
using facetray::scene::Camera;
using facetray::scene::Projection;
using facetray::scene::TransferFunction;

namespace {

TransferFunction constantTransfer(const glm::vec3& rgb, float alpha, float unit_distance) {
    TransferFunction tf;
    tf.colors = {{0.0f, rgb}, {1.0f, rgb}};
    tf.opacity = {{0.0f, alpha}, {1.0f, alpha}};
    tf.unit_distance = unit_distance;
    return tf;
}

// An orthographic camera on the +z axis at z = 2 looking down -z, covering [-1, 1]^2.
Camera orthographicDownZ(float parallel_scale = 1.0f) {
    Camera camera;
    camera.position = {0.0f, 0.0f, 2.0f};
    camera.focal_point = {0.0f, 0.0f, 0.0f};
    camera.projection = Projection::Orthographic;
    camera.parallel_scale = parallel_scale;
    return camera;
}

struct Brick {
    MarchBrick params;
    std::vector<float> voxels;
};

Brick constantBrick(const glm::vec3& lo, const glm::vec3& hi, float value) {
    return Brick{makeMarchBrick(lo, hi, {3, 3, 3}, 0), std::vector<float>(27, value)};
}

// The sub-brick of `grid` over voxel indices [first, last] (inclusive), its voxels
// appended to `buffer`; neighbouring sub-bricks share their boundary voxel plane.
MarchBrick subBrick(const ScalarGrid& grid, const glm::uvec3& first, const glm::uvec3& last,
                    std::vector<float>& buffer) {
    const auto offset = uint32_t(buffer.size());
    for (uint32_t k = first.z; k <= last.z; ++k)
        for (uint32_t j = first.y; j <= last.y; ++j)
            for (uint32_t i = first.x; i <= last.x; ++i) buffer.push_back(grid.at(i, j, k));
    return makeMarchBrick(grid.position(first.x, first.y, first.z), grid.position(last.x, last.y, last.z),
                          last - first + 1u, offset);
}

}  // namespace

// Constant field, constant transfer function: a ray of length L through the brick gives
// opacity 1 - (1 - a)^(L / unit_distance) and colour rgb times it.
TEST(ReferenceMarcher, ConstantFieldReachesTheClosedFormOpacity) {
    const float a = 0.3f, unit_distance = 0.5f;
    const TransferFunction tf = constantTransfer({0.2f, 0.6f, 1.0f}, a, unit_distance);
    const auto table = tf.sampleTable();
    const Brick brick = constantBrick({-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, 0.5f);  // L = 1 along z
    MarchSettings settings;
    settings.step = 1.0f / 64.0f;
    settings.termination_transmittance = 0.0f;
    const MarchFrame frame = makeMarchFrame(orthographicDownZ(), tf, settings, table.size(), 4, 4);
    const RayMarchResult r =
        marchRay(frame, brick.params, brick.voxels, table, facetray::scene::packedCameraRay(frame.camera, 1, 2),
                 glm::vec4(0.0f));
    EXPECT_EQ(r.samples, 64u);  // t in [1, 2): k = 64 .. 127
    const float expected = 1.0f - std::pow(1.0f - a, 1.0f / unit_distance);
    EXPECT_NEAR(r.accumulation.a, expected, 1e-5f);
    EXPECT_NEAR(r.accumulation.r, 0.2f * expected, 1e-5f);
    EXPECT_NEAR(r.accumulation.b, 1.0f * expected, 1e-5f);

    // Finishing blends the background by the remaining transmittance.
    settings.background = {1.0f, 0.0f, 0.0f};
    const MarchFrame with_background = makeMarchFrame(orthographicDownZ(), tf, settings, table.size(), 4, 4);
    const glm::vec4 out = finishPixel(with_background, table, r.accumulation);
    EXPECT_NEAR(out.r, 0.2f * expected + (1.0f - expected), 1e-5f);
    EXPECT_NEAR(out.g, 0.6f * expected, 1e-5f);
    EXPECT_NEAR(out.a, expected, 1e-5f);
}

TEST(ReferenceMarcher, WindowSelectsTheTransferFunctionEntry) {
    TransferFunction tf;
    tf.colors = {{0.0f, {0.0f, 0.0f, 0.0f}}, {1.0f, {1.0f, 1.0f, 1.0f}}};
    tf.opacity = {{0.0f, 0.0f}, {1.0f, 1.0f}};
    tf.s_min = 100.0f;
    tf.s_max = 200.0f;
    tf.unit_distance = 0.5f;
    const auto table = tf.sampleTable(1025);
    const Brick brick = constantBrick({-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, 125.0f);  // s_win = 0.25
    MarchSettings settings;
    settings.step = 0.5f;  // one step equals the unit distance: alpha = 0.25 per sample
    settings.termination_transmittance = 0.0f;
    const MarchFrame frame = makeMarchFrame(orthographicDownZ(), tf, settings, table.size(), 2, 2);
    const RayMarchResult r = marchRay(frame, brick.params, brick.voxels, table,
                                      facetray::scene::packedCameraRay(frame.camera, 0, 0), glm::vec4(0.0f));
    ASSERT_EQ(r.samples, 2u);  // t = 1.0 and 1.5
    EXPECT_NEAR(r.accumulation.a, 1.0f - 0.75f * 0.75f, 1e-6f);
    EXPECT_NEAR(r.accumulation.g, 0.25f * 0.25f + 0.75f * 0.25f * 0.25f, 1e-6f);
}

// A tent along z peaking at z = 0.3, sampled where t = k / 8 lies in [1, 2), i.e. at
// z = 1, 0.875, ..., 0.125: the largest sample is at z = 0.25, value 0.95.
TEST(ReferenceMarcher, MaximumIntensityPicksTheLargestSample) {
    TransferFunction tf;
    tf.colors = {{0.0f, {0.0f, 0.0f, 1.0f}}, {1.0f, {1.0f, 0.0f, 0.0f}}};
    tf.opacity = {{0.0f, 0.0f}, {1.0f, 0.5f}};
    const auto table = tf.sampleTable();
    ScalarGrid grid;
    grid.dims = {2, 2, 11};
    grid.origin = {-1.0f, -1.0f, 0.0f};
    grid.spacing = {2.0f, 2.0f, 0.1f};
    for (uint32_t k = 0; k < 11; ++k)
        for (uint32_t n = 0; n < 4; ++n) grid.values.push_back(1.0f - std::abs(float(k) * 0.1f - 0.3f));
    const MarchBrick brick = makeMarchBrick(grid.boundsMin(), grid.boundsMax(), grid.dims, 0);
    MarchSettings settings;
    settings.step = 0.125f;
    settings.mode = MarchMode::MaximumIntensity;
    settings.background = {0.0f, 1.0f, 0.0f};
    const MarchFrame frame = makeMarchFrame(orthographicDownZ(), tf, settings, table.size(), 2, 2);
    const RayMarchResult r = marchRay(frame, brick, grid.values, table,
                                      facetray::scene::packedCameraRay(frame.camera, 1, 1), glm::vec4(0.0f));
    EXPECT_EQ(r.samples, 8u);
    EXPECT_NEAR(r.accumulation.r, 0.95f, 1e-5f);
    EXPECT_EQ(r.accumulation.a, 1.0f);
    const glm::vec4 out = finishPixel(frame, table, r.accumulation);
    const glm::vec4 c = tf.evaluate(0.95f);
    EXPECT_NEAR(out.r, c.a * c.r, 1e-5f);
    EXPECT_NEAR(out.g, 1.0f - c.a, 1e-5f);
    EXPECT_NEAR(out.a, c.a, 1e-5f);
    // A pixel whose ray misses shows the background only.
    EXPECT_EQ(finishPixel(frame, table, glm::vec4(0.0f)), glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
}

// Transmittance 0.5 per sample falls below 0.1 after the fourth sample.
TEST(ReferenceMarcher, EarlyTerminationStopsAtTheExpectedSample) {
    const TransferFunction tf = constantTransfer({1.0f, 1.0f, 1.0f}, 0.5f, 0.01f);
    const auto table = tf.sampleTable();
    const Brick brick = constantBrick({-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, 0.0f);
    MarchSettings settings;
    settings.step = 0.01f;
    settings.termination_transmittance = 0.1f;
    const MarchFrame frame = makeMarchFrame(orthographicDownZ(), tf, settings, table.size(), 2, 2);
    const auto ray = facetray::scene::packedCameraRay(frame.camera, 0, 1);
    const RayMarchResult r = marchRay(frame, brick.params, brick.voxels, table, ray, glm::vec4(0.0f));
    EXPECT_EQ(r.samples, 4u);
    EXPECT_NEAR(r.accumulation.a, 1.0f - 0.0625f, 1e-5f);
    // A brick behind it takes no sample at all.
    const Brick behind = constantBrick({-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 0.0f}, 0.0f);
    EXPECT_EQ(marchRay(frame, behind.params, behind.voxels, table, ray, r.accumulation).samples, 0u);
    // Without termination every sample of the brick is taken.
    settings.termination_transmittance = 0.0f;
    const MarchFrame full = makeMarchFrame(orthographicDownZ(), tf, settings, table.size(), 2, 2);
    EXPECT_GE(marchRay(full, brick.params, brick.voxels, table, ray, glm::vec4(0.0f)).samples, 99u);
}

// An opaque box at x in [-1, -0.5], y in [0.5, 1] seen by an 8x8 orthographic camera
// spanning [-1, 1]^2 covers exactly the two left columns of the two top rows.
TEST(ReferenceMarcher, OrthographicRaysHitTheExpectedPixels) {
    const TransferFunction tf = constantTransfer({1.0f, 1.0f, 1.0f}, 1.0f, 1.0f);
    const auto table = tf.sampleTable();
    const Brick brick = constantBrick({-1.0f, 0.5f, -0.5f}, {-0.5f, 1.0f, 0.5f}, 1.0f);
    MarchSettings settings;
    settings.step = 0.05f;
    const MarchFrame frame = makeMarchFrame(orthographicDownZ(), tf, settings, table.size(), 8, 8);
    AccumulationImage image(8, 8);
    marchBrick(frame, brick.params, brick.voxels, table, image);
    for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x) EXPECT_EQ(image.at(x, y).a, (x < 2 && y < 2) ? 1.0f : 0.0f) << x << "," << y;
}

// A box centred on the view axis projects as its front face; the pixels it covers are
// those whose centres fall inside the face projected with the camera's own matrices.
TEST(ReferenceMarcher, PerspectiveRaysHitTheExpectedPixels) {
    const TransferFunction tf = constantTransfer({1.0f, 1.0f, 1.0f}, 1.0f, 1.0f);
    const auto table = tf.sampleTable();
    Camera camera;
    camera.position = {0.0f, 0.0f, 4.0f};
    camera.view_angle_deg = 50.0f;
    const uint32_t width = 40, height = 30;
    const Brick brick = constantBrick({-0.7f, -0.45f, -0.5f}, {0.7f, 0.45f, 0.5f}, 1.0f);
    MarchSettings settings;
    settings.step = 0.05f;
    const MarchFrame frame = makeMarchFrame(camera, tf, settings, table.size(), width, height);
    AccumulationImage image(width, height);
    marchBrick(frame, brick.params, brick.voxels, table, image);
    const glm::mat4 clip_from_world = camera.projectionMatrix(float(width) / height, 0.1f, 10.0f) * camera.viewMatrix();
    const glm::vec4 corner = clip_from_world * glm::vec4(0.7f, -0.45f, 0.5f, 1.0f);  // bottom right, front
    const glm::vec2 ndc_extent = glm::abs(glm::vec2(corner) / corner.w);
    uint32_t covered = 0;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const glm::vec2 ndc((x + 0.5f) / width * 2.0f - 1.0f, (y + 0.5f) / height * 2.0f - 1.0f);
            const glm::vec2 margin = glm::abs(glm::abs(ndc) - ndc_extent);
            if (margin.x < 1e-3f || margin.y < 1e-3f) continue;  // a centre on the edge
            const bool inside = std::abs(ndc.x) < ndc_extent.x && std::abs(ndc.y) < ndc_extent.y;
            EXPECT_EQ(image.at(x, y).a, inside ? 1.0f : 0.0f) << x << "," << y;
            covered += inside;
        }
    EXPECT_GT(covered, 50u);
}

// One brick split into two along each axis, marched front to back, gives the image of
// the whole brick: the second brick continues the first one's sample sequence.
TEST(ReferenceMarcher, AdjacentBricksContinueTheSampleSequence) {
    const ScalarGrid grid = sampleGaussianBlobs({17, 13, 15}, randomGaussianBlobs(5, 7));
    TransferFunction tf;
    tf.colors = {{0.0f, {0.1f, 0.2f, 0.9f}}, {0.5f, {0.9f, 0.9f, 0.9f}}, {1.0f, {0.9f, 0.1f, 0.1f}}};
    tf.opacity = {{0.0f, 0.0f}, {0.3f, 0.05f}, {0.6f, 0.9f}, {1.0f, 0.3f}};
    const glm::vec2 range = grid.valueRange();
    tf.s_min = range.x;
    tf.s_max = range.y;
    tf.unit_distance = 0.2f;
    const auto table = tf.sampleTable();
    for (MarchMode mode : {MarchMode::EmissionAbsorption, MarchMode::MaximumIntensity})
        for (int axis = 0; axis < 3; ++axis) {
            Camera camera;
            camera.position = glm::vec3(1.5f, 2.5f, 3.5f);
            camera.position[axis] = 4.0f;  // on the + side of the split plane of this axis
            camera.view_angle_deg = 35.0f;
            MarchSettings settings;
            settings.step = 0.013f;
            settings.mode = mode;
            settings.termination_transmittance = 0.0f;
            const MarchFrame frame = makeMarchFrame(camera, tf, settings, table.size(), 24, 20);

            AccumulationImage whole(24, 20);
            marchBrick(frame, makeMarchBrick(grid.boundsMin(), grid.boundsMax(), grid.dims, 0), grid.values, table,
                       whole);

            std::vector<float> buffer;
            const glm::uvec3 last = grid.dims - 1u;
            glm::uvec3 split_last = last, split_first(0u);
            split_last[axis] = grid.dims[axis] / 2;
            split_first[axis] = split_last[axis];
            const MarchBrick low = subBrick(grid, glm::uvec3(0u), split_last, buffer);
            const MarchBrick high = subBrick(grid, split_first, last, buffer);
            AccumulationImage halves(24, 20);
            marchBrick(frame, high, buffer, table, halves);  // nearer the camera first
            marchBrick(frame, low, buffer, table, halves);

            float largest_difference = 0.0f, total = 0.0f;
            for (size_t n = 0; n < whole.pixels.size(); ++n) {
                const glm::vec4 d = glm::abs(whole.pixels[n] - halves.pixels[n]);
                largest_difference = std::max({largest_difference, d.r, d.g, d.b, d.a});
                total += whole.pixels[n].a;
            }
            EXPECT_LT(largest_difference, 2e-5f) << "mode " << int(mode) << " axis " << axis;
            EXPECT_GT(total, 10.0f);  // the volume is actually in view
        }
}

TEST(ReferenceMarcher, ThreadCountDoesNotChangeTheImage) {
    const ScalarGrid grid = sampleMarschnerLobb({20, 20, 20});
    TransferFunction tf = constantTransfer({1.0f, 0.5f, 0.2f}, 0.4f, 0.1f);
    tf.opacity = {{0.0f, 0.0f}, {1.0f, 0.6f}};
    Camera camera;
    camera.position = {2.0f, 3.0f, 4.0f};
    camera.frameBounds(grid.boundsMin(), grid.boundsMax());
    MarchSettings settings;
    settings.step = 0.02f;
    EXPECT_EQ(renderGridReference(grid, camera, tf, settings, 17, 13, 1),
              renderGridReference(grid, camera, tf, settings, 17, 13, 2));
}

TEST(ReferenceMarcher, ParametersAreChecked) {
    const TransferFunction tf = constantTransfer({1.0f, 1.0f, 1.0f}, 0.5f, 1.0f);
    MarchSettings settings;
    settings.step = 0.0f;
    EXPECT_THROW(makeMarchFrame(orthographicDownZ(), tf, settings, 16, 4, 4), std::invalid_argument);
    settings.step = 0.1f;
    settings.termination_transmittance = 1.0f;
    EXPECT_THROW(makeMarchFrame(orthographicDownZ(), tf, settings, 16, 4, 4), std::invalid_argument);
    EXPECT_THROW(makeMarchBrick({0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 1.0f}, {2, 2, 2}, 0), std::invalid_argument);
    EXPECT_THROW(makeMarchBrick({0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, {2, 1, 2}, 0), std::invalid_argument);
    const MarchFrame frame = makeMarchFrame(orthographicDownZ(), tf, MarchSettings{}, 16, 4, 4);
    const MarchBrick brick = makeMarchBrick({0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, {2, 2, 2}, 0);
    AccumulationImage image(4, 4);
    const std::vector<float> too_few(7, 0.0f);
    EXPECT_THROW(marchBrick(frame, brick, too_few, tf.sampleTable(16), image), std::invalid_argument);
    AccumulationImage wrong_size(4, 5);
    EXPECT_THROW(marchBrick(frame, brick, std::vector<float>(8, 0.0f), tf.sampleTable(16), wrong_size),
                 std::invalid_argument);
}
