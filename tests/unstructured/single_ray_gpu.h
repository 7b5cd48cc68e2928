// One given ray (origin and direction to the bit, entry face and depth, interval and
// accumulation: a TraversalFailure's fields) through one brick on the GPU traversal pass: a
// one-pixel image whose orthographic camera has no extent, so the shader's camera ray is
// exactly (origin, direction), and entry images uploaded instead of rasterised. This replays
// on the GPU the rays the reference replays on the host.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/context.h"
#include "mesh/bricks/bricked_mesh.h"
#include "unstructured/unstructured_support.h"
#include "volume/traversal_failure.h"
#include "volume/unstructured_reference.h"

namespace facetray::unstructured_test {

struct GpuRayResult {
    glm::vec4 accumulation;
    uint32_t exitDepth;
    std::vector<uint32_t> check;  // the traversal-check slot's kTraversalCheckWords words
};

// The frame of `setup` with the camera replaced by the one-pixel camera of the ray.
volume::MarchFrame singleRayFrame(const volume::MarchFrame& frame, const scene::Ray& ray);

// `ray` as traverseRay takes it, traversed by unstructured_traverse.comp (and the traversal
// check) in the frame singleRayFrame(setup.frame, ray): `dispatches` dispatches of the brick
// (the later ones resume the ray where it waits) with a loop budget of loopRunsPerRay (0: the
// device's).
GpuRayResult gpuTraverseRay(gpu::Context& context, const mesh::bricks::Brick& brick, const volume::BrickValues& values,
                            const volume::UnstructuredSampling& sampling, const FrameSetup& setup, const scene::Ray& ray,
                            uint32_t entryFace, uint32_t entryDepth, glm::vec4 accumulation, glm::vec2 interval,
                            uint32_t loopRunsPerRay = 0, uint32_t dispatches = 1);

}  // namespace facetray::unstructured_test
