// The GPU side of surface layers (surface_layers.h has the mathematics and the reference):
// the triangles resident on the device, and the frame-graph passes that peel one layer
// (clear, depth, pick, shade), composite it into the accumulation image, and set the ray
// interval the volume passes render in.
//
// Per frame with K layers (none: addClearRayInterval alone):
//   interval = addRayInterval(graph, pipelines, {}, layer[0].depth)   // (0, depth 0)
//   ... the volume passes, limited to interval ...
//   accumulation = addSurfaceComposite(graph, pipelines, accumulation, layer[0].color)
//   interval = addRayInterval(graph, pipelines, layer[0].depth, layer[1].depth)   // and so on
#pragma once

#include <optional>

#include "gpu/compute_pipeline.h"
#include "gpu/memory.h"
#include "mesh/mesh.h"
#include "graph/frame_graph.h"
#include "volume/structured_march_pass.h"
#include "volume/surface_layers.h"

namespace facetray::volume {

class SurfacePipelines {
public:
    explicit SurfacePipelines(gpu::Context& context);
    const gpu::ComputePipeline& raster() const { return raster_; }
    const gpu::ComputePipeline& shade() const { return shade_; }
    const gpu::ComputePipeline& composite() const { return composite_; }
    const gpu::ComputePipeline& interval() const { return interval_; }

private:
    gpu::ComputePipeline raster_, shade_, composite_, interval_;
};

class DeviceSurfaces {
public:
    DeviceSurfaces(gpu::Context& context, const SurfaceMesh& surfaces);
    uint32_t triangleCount() const { return triangles_; }
    // Every vertex lies in bounds(); no two of a triangle are further apart than
    // largestTriangle(): what bounds the pixels one triangle covers (largestSpanPixels).
    const mesh::Bounds& bounds() const { return bounds_; }
    double largestTriangle() const { return largestTriangle_; }
    const gpu::Buffer& vertices() const { return vertices_; }
    const gpu::Buffer& materialOf() const { return materialOf_; }
    const gpu::Buffer& materials() const { return materials_; }
    VkDeviceSize residentBytes() const { return vertices_.size() + materialOf_.size() + materials_.size(); }

private:
    uint32_t triangles_;
    mesh::Bounds bounds_;
    double largestTriangle_ = 0.0;
    gpu::Buffer vertices_, materialOf_, materials_;
};

struct SurfaceLayerImages {
    graph::ResourceHandle color;  // rgba32f, premultiplied
    graph::ResourceHandle depth;  // r32ui, the depth's float bits (infinity: no surface)
};

// Peels the next layer behind `previousDepth` (invalid: the first layer). A thread per
// triangle loops over the triangle's pixels; the rows are shared among as many threads
// (rowSlices) as keep each under the driver's loop limit, from a bound on the pixels a
// triangle covers (the whole image where the surfaces reach the eye plane).
SurfaceLayerImages addSurfaceLayer(graph::FrameGraph& graph, const SurfacePipelines& pipelines,
                                   const VolumeFrameResources& frame, const DeviceSurfaces& surfaces,
                                   const scene::PackedCamera& camera, uint32_t width, uint32_t height,
                                   graph::ResourceHandle previousDepth);

// The rg32f interval image from the depths around it (invalid near: 0; invalid far: infinity).
graph::ResourceHandle addRayInterval(graph::FrameGraph& graph, const SurfacePipelines& pipelines,
                                     graph::ResourceHandle nearDepth, graph::ResourceHandle farDepth, uint32_t width,
                                     uint32_t height);
// (0, infinity) everywhere: a frame without surfaces.
graph::ResourceHandle addClearRayInterval(graph::FrameGraph& graph, uint32_t width, uint32_t height);

graph::ResourceHandle addSurfaceComposite(graph::FrameGraph& graph, const SurfacePipelines& pipelines,
                                          graph::ResourceHandle accumulation, graph::ResourceHandle color,
                                          uint32_t width, uint32_t height);

}  // namespace facetray::volume
