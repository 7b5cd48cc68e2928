// The Vulkan side of resampled (structured) and empty bricks of a hybrid mesh rendering: a
// brick's boundary shell on the device, and per depth layer the ray setups on its entry and
// exit shells followed by "march_resampled" (shaders/comp/march_resampled.comp), which marches
// the voxels between them and composites into the accumulation image that the unstructured
// bricks share. The mathematics is renderResampledBrickReference (resampled_march_reference.h).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "volume/boundary_shell.h"
#include "volume/ray_setup_pass.h"
#include "volume/resampled_march_reference.h"
#include "volume/structured_march_pass.h"

namespace facetray::volume {

// A boundary shell resident on the device: one face and one vertex array, entered through
// the entry list and left through the exit list (the same faces, marked turned around).
struct ShellBuffers {
    ShellBuffers(gpu::Context& context, const BoundaryShell& shell);
    gpu::Buffer words, vertices, entryFaces, exitFaces;
    uint32_t faceCount = 0;
    uint32_t maxFaceTriangles = 0;  // the same faces either way
    RaySetupBrick entry() const { return {words, vertices, entryFaces, faceCount, maxFaceTriangles}; }
    RaySetupBrick exit() const { return {words, vertices, exitFaces, faceCount, maxFaceTriangles}; }
    VkDeviceSize bytes() const;
};

class ResampledMarchPipeline {
public:
    explicit ResampledMarchPipeline(gpu::Context& context);
    const gpu::ComputePipeline& march() const { return march_; }

private:
    gpu::ComputePipeline march_;
};

struct ResampledLayer {
    graph::ResourceHandle accumulation;  // the new version
    graph::ResourceHandle nextStart;     // r32ui: where the next layer starts (as an exit depth)
};

// Adds one depth layer of a resampled or empty brick: ray setup on the entry shell from
// previousExit (invalid: layer 0), ray setup on the exit shell from that entry, then the march
// over view.rect, each ray limited to the rg32f rayInterval (surface_pass.h: addRayInterval,
// addClearRayInterval). voxels and their occupancy words (empty_space.h:
// resampledOccupancyWords): any buffers for an empty brick.
ResampledLayer addResampledLayer(graph::FrameGraph& graph, const RaySetupPipelines& setup,
                                 const ResampledMarchPipeline& pipeline, const VolumeFrameResources& frame,
                                 const ShellBuffers& shell, const gpu::Buffer& voxels, const gpu::Buffer& occupancy,
                                 const ResampledBrickParams& params, const RaySetupView& view,
                                 graph::ResourceHandle previousExit, graph::ResourceHandle rayInterval,
                                 graph::ResourceHandle accumulation);

}  // namespace facetray::volume
