// The plain C++ reference of the structured-brick marching pass: the specification that
// shaders/comp/march_structured.comp implements operation for operation.
//
// Sample placement: samples lie at the global ray parameters t = k * step (k = 0, 1, ...,
// t measured from the ray origin along the unit direction), restricted to the half-open
// interval [t_enter, t_exit) where the ray (t >= 0) crosses the brick box. Bricks that
// share a face compute that face's t identically, so marching adjacent bricks in front-
// to-back order continues one sample sequence with no sample taken twice or skipped
// (thesis Figure 2.9), and the result equals one brick covering both.
//
// Interpolation: voxels are vertex centred (voxel (i,j,k) at bounds_min + (i,j,k) /
// (resolution - 1) * extent); trilinear, lerping along x, then y, then z.
//
// Accumulation image (RGBA float, row 0 at the top), starting from zero:
//   emission-absorption and iso-surface: rgb = premultiplied colour accumulated front to
//                        back, a = 1 - T (eq. 2.8, 2.9 with alpha = 1 - (1 - a)^(step/unit_distance)
//                        and colour and a from classifySample, optical_model.h);
//                        a brick or ray stops once T < termination transmittance.
//   maximum intensity:   r = largest windowed sample so far, a = 1 once any sample was taken.
// finishPixel turns it into the output colour over the background.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/transfer_function.h"
#include "volume/march_params.h"
#include "volume/scalar_grid.h"

namespace facetray::volume {

struct AccumulationImage {
    AccumulationImage(uint32_t w, uint32_t h) : width(w), height(h), pixels(size_t(w) * h, glm::vec4(0.0f)) {}
    uint32_t width;
    uint32_t height;
    std::vector<glm::vec4> pixels;  // row-major, row 0 at the top

    glm::vec4& at(uint32_t x, uint32_t y) { return pixels[size_t(y) * width + x]; }
    const glm::vec4& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

// The ray parameters [t_enter, t_exit) of the ray (t >= 0) inside the box [lo, hi]; false if
// none (ray_box.glsl's intersectBox).
bool intersectBox(const scene::Ray& ray, const glm::vec3& lo, const glm::vec3& hi, float& t_enter, float& t_exit);
// The same for the brick's bounds.
bool intersectBrick(const scene::Ray& ray, const MarchBrick& brick, float& t_enter, float& t_exit);

// The trilinearly interpolated voxel value at world position p (clamped to the brick).
float sampleBrick(const MarchBrick& brick, std::span<const float> voxels, const glm::vec3& p);

struct RayMarchResult {
    glm::vec4 accumulation;
    uint32_t samples;  // samples composited in this brick
};

// One ray through one brick, continuing from `accumulation`.
RayMarchResult marchRay(const MarchFrame& frame, const MarchBrick& brick, std::span<const float> voxels,
                        std::span<const glm::vec4> table, const scene::Ray& ray, glm::vec4 accumulation);

// Every pixel's ray through one brick, composited into `image` (its size must match the
// frame's). Rows are split over `threads` threads; the result does not depend on it.
void marchBrick(const MarchFrame& frame, const MarchBrick& brick, std::span<const float> voxels,
                std::span<const glm::vec4> table, AccumulationImage& image, unsigned threads = 1);

// Output RGBA (straight colour over the background, alpha = coverage):
//   emission-absorption, iso-surface: rgb = acc.rgb + (1 - acc.a) * background, alpha = acc.a
//   maximum intensity:   c = table(acc.r); rgb = c.rgb * c.a + (1 - c.a) * background,
//                        alpha = c.a; a pixel without samples shows the background.
// (mode and background from the frame)
glm::vec4 finishPixel(const MarchFrame& frame, std::span<const glm::vec4> table, const glm::vec4& accumulation);
std::vector<glm::vec4> finishImage(const MarchFrame& frame, std::span<const glm::vec4> table,
                                   const AccumulationImage& image);

// The whole grid as one brick: frame, table, march and finish. Returns rows top to bottom.
std::vector<glm::vec4> renderGridReference(const ScalarGrid& grid, const scene::Camera& camera,
                                           const scene::TransferFunction& transfer,
                                           const MarchSettings& settings, uint32_t width, uint32_t height,
                                           unsigned threads = 1);

}  // namespace facetray::volume
