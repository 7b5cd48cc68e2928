// Meshes, cameras and brute-force answers for the ray setup tests.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/mesh.h"
#include "scene/camera.h"
#include "volume/ray_setup_reference.h"

namespace facetray::ray_setup_test {

inline constexpr uint32_t kImageSize = 64;

// Unit hexahedra on the cells (i, j, k) of a dims grid for which occupied() holds, faces
// matched, boundary faces outward (so a non-convex block when cells are left out).
mesh::Mesh voxelMesh(glm::uvec3 dims, const std::function<bool(glm::uvec3)>& occupied);

// An L of unit hexahedra in the x-y plane, one cell thick: x in [0, 2] for all y in [0, 4],
// plus the arm x in [2, 4], y in [0, 2]; the notch x, y in [2, 4] is empty.
mesh::Mesh lShapedBlock();

// A wide perspective view from inside the L's upper arm across the notch at the right arm:
// the faces around the eye cross the eye plane.
scene::Camera eyeInsideTheL();

// A wide perspective view from the centre of the mesh's bounding box.
scene::Camera eyeInside(const mesh::Mesh& mesh);

// Orthographic, looking down -z at the box [0, 4]^2 in x and y, with square pixels of 1/8
// whose centres lie exactly on the lines x, y = 0, 1, .. 4 (pixel columns and rows 16 + 8k,
// rows counted from the top), so rays run along shared edges and through shared vertices.
scene::Camera gridAlignedHeadOn();

// A generator spec ("gen:...") or "hotRoomDual" (the shared OpenFOAM case).
mesh::Mesh loadTestMesh(const std::string& source);

// The whole mesh as one brick.
mesh::bricks::Brick wholeMeshBrick(const mesh::Mesh& mesh);

// A camera looking along `direction` at the box, framing it (frameBounds).
scene::Camera viewOf(const mesh::Bounds& box, glm::vec3 direction, scene::Projection projection);

// Every boundary triangle against every pixel, no projection bounds: what the rasterising
// reference must equal.
volume::RaySetupLayer bruteForceRaySetup(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera,
                                         uint32_t width, uint32_t height, std::span<const float> tMin);

// Per pixel, where the ray leaves the submesh after the layer's entry: the nearest boundary
// face crossed against its normal beyond entryT; +infinity where the layer has no entry
// (the next layer's tMin: those pixels are done).
std::vector<float> submeshExit(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera,
                               const volume::RaySetupLayer& layer);

// tMin on every n-th pixel only (+infinity elsewhere), to keep brute force on big bricks short.
std::vector<float> everyNthPixel(std::span<const float> tMin, uint32_t n);

// The t at which the ray of pixel (x, y) crosses face `faceReference` of the brick along its
// normal, beyond tMin (+infinity if it does not).
float faceEntryT(const mesh::bricks::Brick& brick, const scene::PackedCamera& camera, uint32_t x, uint32_t y,
                 uint32_t faceReference, float tMin);

// Ray parameters [near, far] where the ray of pixel (x, y) is inside the box shrunk
// (margin < 0) or grown (margin > 0) by `margin`, in double precision; false if it misses.
bool rayHitsBox(const scene::PackedCamera& camera, uint32_t x, uint32_t y, const mesh::Bounds& box, double margin);

}  // namespace facetray::ray_setup_test
