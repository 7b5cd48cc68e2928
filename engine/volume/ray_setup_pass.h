// Brick ray setup on the GPU (thesis §2.4.2.2): per brick and depth layer, the frame-graph
// passes that find where each pixel's ray enters the brick's submesh boundary. The result
// equals referenceRaySetup (ray_setup_reference.h) pixel for pixel:
//   entry_face   r32ui  face reference (address | flag bit 30), 0xFFFFFFFF: no entry
//   entry_depth  r32ui  floatBitsToUint(t) of that entry, 0xFFFFFFFF: no entry
// A layer after the first starts each pixel where the previous layer's traversal left the
// submesh: its exit_depth image (floatBitsToUint(t); 0xFFFFFFFF or any other non-finite
// pattern, such as the traversal's failure markers: pixel done).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "scene/camera.h"
#include "volume/ray_setup_reference.h"

namespace facetray::volume {

// Push constants of ray_setup_depth.comp and ray_setup_face.comp (shaders/include/ray_setup.glsl).
struct RaySetupPush {
    scene::PackedCamera camera;
    glm::uvec4 sizes;  // image width, image height, boundary face count, start offset in ulps
    glm::ivec4 rect;   // x0, y0, x1, y1: the only pixels written (inclusive)
    glm::uvec4 rows;   // x: row slices (sharedRowSlices); each invocation takes every x-th row
    glm::vec4 boxMin;  // xyz: the box rays are walked to (RaySetupBrick::walkTo); w: 1 with one, 0 without
    glm::vec4 boxMax;  // xyz
};
static_assert(sizeof(RaySetupPush) == 160);

// The most triangles any of the listed faces of a TSFSL array is drawn as (faceTriangle).
uint32_t largestFaceTriangleCount(std::span<const uint32_t> words, std::span<const uint32_t> faceReferences);

class RaySetupPipelines {
public:
    explicit RaySetupPipelines(gpu::Context& context);
    const gpu::ComputePipeline& depth() const { return depth_; }
    const gpu::ComputePipeline& face() const { return face_; }
    const gpu::ComputePipeline& resolve() const { return resolve_; }
    const gpu::ComputePipeline& arguments() const { return arguments_; }
    // The lanes that share each triangle's pixels (sharedRowSlices).
    uint32_t subgroupSize() const { return subgroupSize_; }

private:
    uint32_t subgroupSize_;
    gpu::ComputePipeline depth_;
    gpu::ComputePipeline face_;
    gpu::ComputePipeline resolve_;
    gpu::ComputePipeline arguments_;
};

// A brick's device arrays (docs/tsfsl-layout.md), owned by the caller.
struct RaySetupBrick {
    const gpu::Buffer& words;
    const gpu::Buffer& vertices;
    const gpu::Buffer& boundaryFaces;
    uint32_t boundaryFaceCount;
    uint32_t maxFaceTriangles;  // largestFaceTriangleCount of the boundary faces
    // A brick's box, where its cells reach beyond it: rays are walked to it (referenceRaySetup).
    std::optional<SetupBox> walkTo;
};

struct RaySetupView {
    scene::PackedCamera camera;
    uint32_t width, height;
    // Only these pixels are set up, the rest stay "no entry" (projectedBoxRect limits a
    // brick to its screen box); none: the whole image.
    std::optional<PixelRect> rect;
    // Hits count from this many ulps beyond each finite start depth (0: right after it); the
    // reference equivalent is a tMin moved on by as many ulps.
    uint32_t startUlps = 0;
    // The most pixels a boundary face spans along x or y (largestFacePixels); infinity: the
    // whole rect. Bounds the rows and columns the invocations of a face loop over.
    float largestFacePixels = std::numeric_limits<float>::infinity();
};

struct RaySetupImages {
    graph::ResourceHandle entryFace;
    graph::ResourceHandle entryDepth;
};

// Adds "ray_setup_clear", "ray_setup_arguments" (with startRays), "ray_setup_depth",
// "ray_setup_resolve" (bricks with walkTo) and "ray_setup_face" for one brick and layer.
// previousExitDepth: the exit_depth image of the previous layer's traversal; an invalid
// handle for layer 0 (every pixel then starts at t = 0). startTiles: the previous layer's
// next_layer_tiles (traversal_check_pass.h), where the rays that go on lie; invalid: look
// everywhere. startRays: the previous layer's next_layer_rays; where it is 0 no ray goes on
// and the layer dispatches nothing (the cleared images are its answer); invalid: dispatch.
// Returns the two new images (transients of the graph: mark them as outputs or read them in
// a later pass).
RaySetupImages addRaySetup(graph::FrameGraph& graph, const RaySetupPipelines& pipelines, const RaySetupBrick& brick,
                           const RaySetupView& view, graph::ResourceHandle previousExitDepth,
                           graph::ResourceHandle startTiles = {}, graph::ResourceHandle startRays = {});

}  // namespace facetray::volume
