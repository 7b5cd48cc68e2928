// Parameters of the structured-brick marching pass, shared bit for bit by the C++
// reference (reference_marcher.h) and shaders/comp/march_structured.comp. The layouts
// mirror shaders/include/march_params.glsl; every member is a 16-byte vector, so std140,
// std430 and C++ agree without padding rules.
//
// Shader interface (descriptor set 0):
//   binding 0  storage buffer  MarchFrame                  once per frame
//   binding 1  uniform texel buffer  r32f voxels            the brick's, x fastest
//   binding 2  uniform texel buffer  rgba32f transfer_table the RGBA table
//   binding 3  storage image   rgba32f accumulation       read and written
//   binding 4  storage buffer  uint occupancy[]           macro cells (empty_space.h)
//   binding 5  storage buffer  MarchBrick (std430, 64 bytes), the parameters of each brick dispatch
// Local size 8x8; dispatch ceil(width / 8) x ceil(height / 8) x 1.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "scene/transfer_function.h"

namespace facetray::volume {

enum class MarchMode : uint32_t {
    EmissionAbsorption = 0,  // front to back, eq. 2.8 and 2.9, lambda = DOI (eq. 2.16)
    MaximumIntensity = 1,    // tf(max windowed sample)
    IsoSurface = 2,          // front to back, lambda = DOI * tent(s_win) (eq. 2.17)
};

// The boundary styles of optical_model.h, as the shaders number them.
enum class BoundaryStyle : uint32_t {
    None = 0,
    Silhouette = 1,
    Shaded = 2,
    ShadedBackSilhouetteFront = 3,
};

// What a user chooses besides camera and transfer function.
struct MarchSettings {
    float step = 0.01f;  // world-space distance between samples along a ray
    MarchMode mode = MarchMode::EmissionAbsorption;
    float termination_transmittance = 1.0f / 255.0f;  // stop once T falls below this
    glm::vec3 background{0.0f};  // composited behind the volume by finishPixel
    float focus_opacity = 1.0f;      // f_alpha (Table 2.2)
    float context_luminance = 0.0f;  // c_l (Table 2.2)
    BoundaryStyle boundary = BoundaryStyle::None;
    glm::vec3 boundary_color{1.0f};  // b_c
    float boundary_opacity = 0.5f;   // c_alpha
    float silhouette_exponent = 4.0f;  // p
};

// Once per frame: every brick of the frame marches the same sample sequence t = k * step.
struct MarchFrame {
    scene::PackedCamera camera;  // 80 bytes
    // x: s_min, y: 1 / (s_max - s_min), z: step / unit_distance (the opacity exponent),
    // w: step
    glm::vec4 window_and_step;
    // xyz: background colour, w: termination transmittance
    glm::vec4 background_and_termination;
    // x: mode (MarchMode), y: transfer table entries, z: image width, w: image height
    glm::uvec4 mode_table_size;
    // x: focus opacity f_alpha, y: context luminance c_l, z: boundary opacity c_alpha,
    // w: silhouette exponent p
    glm::vec4 optics;
    // rgb: boundary colour b_c, w: BoundaryStyle (a small whole number, exact in a float)
    glm::vec4 boundary;
};
static_assert(sizeof(MarchFrame) == 160);
static_assert(offsetof(MarchFrame, window_and_step) == 80);
static_assert(offsetof(MarchFrame, background_and_termination) == 96);
static_assert(offsetof(MarchFrame, mode_table_size) == 112);
static_assert(offsetof(MarchFrame, optics) == 128);
static_assert(offsetof(MarchFrame, boundary) == 144);

// Once per brick: an axis-aligned box holding resolution.x * .y * .z vertex-centred voxels
// (voxel (0,0,0) at bounds_min, voxel res - 1 at bounds_max).
struct MarchBrick {
    glm::vec4 bounds_min;   // xyz, w: 0
    glm::vec4 bounds_max;   // xyz, w: 0
    glm::vec4 voxel_scale;  // xyz: (resolution - 1) / (bounds_max - bounds_min), w: 0
    glm::uvec4 resolution;  // xyz: voxels per axis (>= 2), w: offset of voxel 0 in the buffer
};
static_assert(sizeof(MarchBrick) == 64);
static_assert(offsetof(MarchBrick, voxel_scale) == 32);
static_assert(offsetof(MarchBrick, resolution) == 48);

// Throws std::invalid_argument for a non-positive step, a termination threshold outside
// [0, 1), opacities or luminance outside [0, 1], a non-positive exponent, and what Camera::validate and TransferFunction::validate throw.
MarchFrame makeMarchFrame(const scene::Camera& camera, const scene::TransferFunction& transfer,
                          const MarchSettings& settings, size_t table_entries, uint32_t width,
                          uint32_t height);

// Throws std::invalid_argument for an empty box or fewer than 2 voxels along an axis.
MarchBrick makeMarchBrick(const glm::vec3& bounds_min, const glm::vec3& bounds_max,
                          const glm::uvec3& resolution, uint32_t voxel_offset);

}  // namespace facetray::volume
