// The plain C++ reference renderer of polyhedral meshes (thesis §2.4.2): bricks in kD-tree
// front-to-back order, per brick the depth layers of ray setup (ray_setup_reference.h) and
// the TSFSL traversal (unstructured_traversal.h), then finishPixel. The GPU renderer runs the
// same stages as frame-graph passes and must match it.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/fields.h"
#include "volume/march_params.h"
#include "volume/reference_marcher.h"
#include "volume/surface_layers.h"
#include "volume/unstructured_mean_value.h"
#include "volume/unstructured_params.h"

namespace facetray::volume {

// A traversal failure marker (isTraversalFailure) found in an exit_depth image.
class TraversalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A mesh field (one scalar per mesh cell or point) and its DOI (the same length; empty:
// 1 everywhere) as the brick's (scalar, DOI) array: per local cell for cell data, per local
// vertex (the first pointCount) for point data. Throws std::invalid_argument when a field is
// too short for the brick's indices.
using BrickValues = std::vector<VertexValue>;
BrickValues gatherBrickValues(const mesh::bricks::Brick& brick, std::span<const float> field,
                              mesh::FieldLocation location, std::span<const float> doi = {});
std::vector<BrickValues> gatherBrickValues(const mesh::bricks::BrickedMesh& bricked, std::span<const float> field,
                                           mesh::FieldLocation location, std::span<const float> doi = {});

// Bricks front to back for the camera: by view direction for orthographic, by eye for perspective.
std::vector<uint32_t> brickOrder(const mesh::bricks::KdTree& tree, const scene::PackedCamera& camera);

// Throws TraversalError naming the brick, the layer, the pixel and the failure when
// exitDepth (row-major, `width` wide) holds a failure marker.
void checkExitDepths(std::span<const uint32_t> exitDepth, uint32_t width, uint32_t brick, uint32_t layer);

struct UnstructuredReferenceResult {
    AccumulationImage accumulation;
    std::vector<glm::vec4> image;  // finishPixel of every pixel, rows top to bottom
    uint32_t layers = 0;           // depth layers run, summed over bricks
    // Rays that met a brick's mesh again after its last depth layer (maxLayers), summed over
    // bricks: their pixels miss what lies behind.
    uint32_t raysPastLastLayer = 0;
};

// What renderUnstructuredBrickReference ran of one brick.
struct BrickReferenceLayers {
    uint32_t layers = 0;             // depth layers
    uint32_t raysPastLastLayer = 0;  // rays one more layer would have started
};

// Renders every brick front to back, at most maxLayers depth layers per brick. brickValues
// are per brick as gatherBrickValues makes them: cell data for SamplingMode::Constant, point
// data for the others. Rows split over `threads`; the result does not depend on it. Throws
// TraversalError on a traversal failure, std::invalid_argument for mismatched inputs.
UnstructuredReferenceResult renderUnstructuredReference(const mesh::bricks::BrickedMesh& bricked,
                                                        const std::vector<BrickValues>& brickValues,
                                                        const MarchFrame& frame, std::span<const glm::vec4> table,
                                                        const UnstructuredSampling& sampling, uint32_t maxLayers,
                                                        unsigned threads = 1);
// The same with a sampling per brick (projectedCellPixels <= 1: Constant with cell values),
// and surface layers (surface_layers.h) composited in visibility order.
UnstructuredReferenceResult renderUnstructuredReference(const mesh::bricks::BrickedMesh& bricked,
                                                        const std::vector<BrickValues>& brickValues,
                                                        const MarchFrame& frame, std::span<const glm::vec4> table,
                                                        const std::vector<UnstructuredSampling>& sampling,
                                                        uint32_t maxLayers, unsigned threads = 1,
                                                        std::span<const SurfaceLayer> surfaces = {});

// One brick (mesh brick `index`, for errors) of renderUnstructuredReference, composited into
// `accumulation`, each ray limited to its interval (empty: the whole ray); returns the depth
// layers run and the rays a layer after the last would have started (the ray setup of one
// more found them an entry: startsLayer). The hybrid renderer's reference mixes these with
// renderResampledBrickReference.
BrickReferenceLayers renderUnstructuredBrickReference(const mesh::bricks::Brick& brick, uint32_t index,
                                                      const BrickValues& values, const UnstructuredSampling& sampling,
                                                      const MarchFrame& frame, std::span<const glm::vec4> table,
                                                      uint32_t maxLayers, AccumulationImage& accumulation,
                                                      unsigned threads = 1, std::span<const glm::vec2> intervals = {});

}  // namespace facetray::volume
