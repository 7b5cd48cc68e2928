// The Vulkan side of polyhedral rendering: a bricked mesh resident on the GPU (per brick its
// TSFSL words, vertex texels (device_vertices.h), boundary entries and field values, one
// buffer each so every one stays below the device's storage-buffer range) and the frame-graph
// pass that traverses one depth layer of one brick (shaders/comp/unstructured_traverse.comp).
// The mathematics is the C++ reference in unstructured_traversal.h.
//
// Per frame, for every brick in brickOrder() and every layer (as renderUnstructuredReference):
//   RaySetupImages entry = addRaySetup(graph, setupPipelines, volume.raySetupBrick(b), view, previousExit);
//   TraversalImages out = addUnstructuredTraversal(graph, pipelines, frameResources, volume, b,
//                                                  entry.entryFace, entry.entryDepth, accumulation,
//                                                  rayInterval, {failures, slot},
//                                                  {resume, &resumeBuffer, dispatches[slot]}, width, height, rect);
//   accumulation = out.accumulation; previousExit = out.exitDepth; resume = out.resume;
//   failures = addTraversalCheck(graph, checkPipeline, out.exitDepth, out.failures, slot, rect);
// between addClearAccumulation and addFinishComposite (structured_march_pass.h); then, if
// dispatches.growWhereRaysWaited(resumeBuffer.records(), ...), the same frame again.
#pragma once

#include <compare>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "gpu/texel_buffer.h"
#include "graph/frame_graph.h"
#include "mesh/bricks/bricked_mesh.h"
#include "volume/ray_setup_pass.h"
#include "volume/structured_march_pass.h"
#include "volume/traversal_resume_pass.h"
#include "volume/unstructured_params.h"
#include "volume/unstructured_reference.h"

namespace facetray::volume {

class UnstructuredVolume {
public:
    // brickValues as gatherBrickValues makes them: per local cell for SamplingMode::Constant,
    // per local point otherwise. Throws std::invalid_argument when they do not fit the bricks.
    UnstructuredVolume(gpu::Context& context, const mesh::bricks::BrickedMesh& bricked,
                       const std::vector<BrickValues>& brickValues, const UnstructuredSampling& sampling);
    // A sampling per brick (see update).
    UnstructuredVolume(gpu::Context& context, const mesh::bricks::BrickedMesh& bricked,
                       const std::vector<BrickValues>& brickValues,
                       const std::vector<UnstructuredSampling>& sampling);

    // brickCount bricks, none resident yet (setResident makes them so).
    UnstructuredVolume(gpu::Context& context, uint32_t brickCount);

    uint32_t brickCount() const { return uint32_t(bricks_.size()); }
    // Holds device data for exactly the marked bricks (the memory manager's unstructured ones):
    // bricks leaving free their buffers first, bricks staying keep theirs, new ones upload
    // their TSFSL words and boundary entries. Their vertex texels and values come with the
    // next update(), which skips the others.
    void setResident(const mesh::bricks::BrickedMesh& bricked, const std::vector<bool>& resident);
    bool resident(uint32_t brick) const { return bool(bricks_[brick].words); }
    // New values (another field or time step, or cell data for the constant mode) and sampling.
    // `bricked` is the mesh the bricks were uploaded from: its vertices share their device
    // texels with the values (device_vertices.h).
    void update(const mesh::bricks::BrickedMesh& bricked, const std::vector<BrickValues>& brickValues,
                const UnstructuredSampling& sampling);
    // The same with a sampling per brick (projectedCellPixels <= 1: Constant with cell values).
    void update(const mesh::bricks::BrickedMesh& bricked, const std::vector<BrickValues>& brickValues,
                const std::vector<UnstructuredSampling>& sampling);

    const UnstructuredBrickParams& params(uint32_t brick) const { return bricks_[brick].params; }
    // Whether the brick has faces of more than four vertices (centroid fans).
    bool hasFanFaces(uint32_t brick) const { return bricks_[brick].fanFaces; }
    // Whether every cell of the brick is a tetrahedron (mesh::bricks::Brick::tetrahedra).
    bool hasOnlyTetrahedra(uint32_t brick) const { return bricks_[brick].tetrahedra; }
    // The traversal reads words, vertices and values through texel buffers, the ray setup
    // the same words and vertices as storage buffers. values: the DOI per vertex (r32f) with
    // point values, (scalar, DOI) per cell (rg32f) with cell values.
    const gpu::TexelBuffer& words(uint32_t brick) const { return bricks_[brick].words; }
    const gpu::TexelBuffer& vertices(uint32_t brick) const { return bricks_[brick].vertices; }
    const gpu::Buffer& boundaryFaces(uint32_t brick) const { return bricks_[brick].boundaryFaces; }
    const gpu::TexelBuffer& values(uint32_t brick) const { return bricks_[brick].values; }
    // rgba32ui: the neighbour table (mesh/tsfsl/tetrahedron_table.h) of a brick of tetrahedra,
    // one unread texel for others.
    const gpu::TexelBuffer& tetrahedronTable(uint32_t brick) const { return bricks_[brick].tetrahedronTable; }
    // What the ray setup passes read of the brick.
    RaySetupBrick raySetupBrick(uint32_t brick) const;
    VkDeviceSize residentBytes() const;

private:
    struct DeviceBrick {
        UnstructuredBrickParams params{};
        uint32_t cellCount = 0, pointCount = 0, boundaryFaceCount = 0, maxFaceTriangles = 0;
        bool fanFaces = false;
        bool tetrahedra = false;
        gpu::TexelBuffer words, vertices;
        gpu::Buffer boundaryFaces;
        gpu::TexelBuffer values;
        gpu::TexelBuffer tetrahedronTable;
    };
    static DeviceBrick upload(gpu::Context& context, const mesh::bricks::Brick& brick);
    gpu::Context& context_;
    std::vector<DeviceBrick> bricks_;
};

// What the traversal shader is specialised to (its specialization constants): the brick's
// sampling mode, whether it has fan faces and whether its cells are all tetrahedra, the frame's
// compositing mode and boundary style.
struct TraversalVariant {
    SamplingMode sampling = SamplingMode::Linear;
    MarchMode compositing = MarchMode::EmissionAbsorption;
    BoundaryStyle boundary = BoundaryStyle::None;
    bool fans = true;
    bool tetrahedra = false;
    auto operator<=>(const TraversalVariant&) const = default;
};

// The traversal pipelines, one per variant, each built the first time a brick needs it.
class UnstructuredPipelines {
public:
    explicit UnstructuredPipelines(gpu::Context& context) : context_(context) {}
    const gpu::ComputePipeline& traverse(const TraversalVariant& variant);

private:
    gpu::Context& context_;
    std::map<TraversalVariant, std::unique_ptr<gpu::ComputePipeline>> traverse_;
};

struct TraversalImages {
    graph::ResourceHandle accumulation;  // the new version of the accumulation image
    graph::ResourceHandle exitDepth;     // r32ui, for the next layer's ray setup
    graph::ResourceHandle failures;      // the new version of the failures buffer
    graph::ResourceHandle resume;        // the new version of the resume buffer
};

// Where a failed ray records its state: a buffer of traversal-check slots
// (traversal_check_pass.h) and this brick and layer's slot in it.
struct TraversalCheckSlot {
    graph::ResourceHandle failures;
    uint32_t slot = 0;
};

// Adds "tsfsl_traverse" for one brick and depth layer, and after it resume.dispatches - 1
// "tsfsl_resume" dispatches that carry on the rays that used their loop budget
// (traversal_resume_pass.h; zero groups where none waits). Reads the ray-setup images and the
// rg32f ray interval (surface_pass.h: addRayInterval, addClearRayInterval), modifies
// the accumulation image and writes a new exit_depth image (a transient of the graph), for
// the pixels of `rect` only (the brick's projectedBoxRect, the one its ray setup used; pixels
// outside it keep their accumulation and have no exit depth). exit_depth may hold
// isTraversalFailure markers: addTraversalCheck counts them within the same rectangle; the
// first failed ray of the slot writes its TraversalFailure there (traversal_failure.h). The
// pipeline is the variant of the brick's sampling and the frame's compositing and boundary.
TraversalImages addUnstructuredTraversal(graph::FrameGraph& graph, UnstructuredPipelines& pipelines,
                                         const VolumeFrameResources& frame, const UnstructuredVolume& volume,
                                         uint32_t brick, graph::ResourceHandle entryFace,
                                         graph::ResourceHandle entryDepth, graph::ResourceHandle accumulation,
                                         graph::ResourceHandle rayInterval, const TraversalCheckSlot& check,
                                         const TraversalResume& resume, uint32_t width, uint32_t height,
                                         const PixelRect& rect);

}  // namespace facetray::volume
