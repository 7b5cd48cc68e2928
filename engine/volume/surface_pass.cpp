#include "volume/surface_pass.h"

#include <algorithm>

#include "volume/driver_loop_limit.h"

namespace facetray::volume {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

namespace {

constexpr uint32_t kPickMode = 1u, kHasPrevious = 2u;

struct RasterParams {
    scene::PackedCamera camera;
    glm::uvec4 sizes;
    glm::uvec4 rows;  // x: row slices; thread (triangle, slice) takes every x-th row from the slice-th
};

// A triangle's pixel box is at most its span (largestSpanPixels) and the pixels the raster's
// rounding adds (up to 4, one more for the GPU's rounding of the projection), and the image.
uint32_t rasterRowSlices(const DeviceSurfaces& surfaces, const scene::PackedCamera& camera, uint32_t width,
                         uint32_t height) {
    const float span = largestSpanPixels(surfaces.bounds(), surfaces.largestTriangle(), camera);
    return rowSlices(coveredSide(span, 5u, height), coveredSide(span, 5u, width), 1u);
}

void addRasterPass(FrameGraph& graph, const SurfacePipelines& pipelines, const DeviceSurfaces& surfaces,
                   const RasterParams& params, const char* name, ResourceHandle previous, ResourceHandle& depth,
                   ResourceHandle& triangle) {
    const bool pick = (params.sizes.w & kPickMode) != 0u;
    graph.addPass(
        name,
        [&](PassBuilder& b) {
            if (previous.valid()) b.read(previous);
            if (pick) {
                b.read(depth);
                triangle = b.modify(triangle);
            } else {
                depth = b.modify(depth);
            }
        },
        [&pipelines, &surfaces, params, previous, depth, triangle](PassContext& ctx) {
            // Layer 0 has no previous depth; the shader does not read the image it gets instead.
            gpu::BoundResource resources[] = {surfaces.vertices(), ctx.image(previous.valid() ? previous : depth),
                                              ctx.image(depth), ctx.image(triangle)};
            pipelines.raster().dispatch(ctx.commandBuffer(), resources, &params, gpu::groupCount(surfaces.triangleCount(), 64),
                                        params.rows.x);
        });
}

}  // namespace

SurfacePipelines::SurfacePipelines(gpu::Context& context)
    : raster_(context, {"surface_raster.comp",
                        {gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                         gpu::BindingType::StorageImage},
                        sizeof(RasterParams)}),
      shade_(context, {"surface_shade.comp",
                       {gpu::BindingType::StorageBuffer, gpu::BindingType::UniformTexelBuffer,
                        gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                        gpu::BindingType::StorageBuffer, gpu::BindingType::StorageImage, gpu::BindingType::StorageImage},
                       0}),
      composite_(context, {"surface_composite.comp", {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage},
                           sizeof(glm::uvec4)}),
      interval_(context, {"ray_interval.comp",
                          {gpu::BindingType::StorageImage, gpu::BindingType::StorageImage, gpu::BindingType::StorageImage},
                          sizeof(glm::uvec4)}) {}

DeviceSurfaces::DeviceSurfaces(gpu::Context& context, const SurfaceMesh& surfaces)
    : triangles_(uint32_t(surfaces.triangleCount())),
      vertices_(gpu::deviceArray(context, surfaces.vertices)),
      materialOf_(gpu::deviceArray(context, surfaces.materialOf)),
      materials_(gpu::deviceArray(context, surfaces.materials)) {
    for (size_t t = 0; t < surfaces.triangleCount(); ++t) {
        const glm::dvec3 a(surfaces.vertices[3 * t]), b(surfaces.vertices[3 * t + 1]), c(surfaces.vertices[3 * t + 2]);
        for (const glm::dvec3& p : {a, b, c}) bounds_.extend(p);
        largestTriangle_ = std::max({largestTriangle_, glm::distance(a, b), glm::distance(b, c), glm::distance(c, a)});
    }
}

SurfaceLayerImages addSurfaceLayer(FrameGraph& graph, const SurfacePipelines& pipelines, const VolumeFrameResources& frame,
                                   const DeviceSurfaces& surfaces, const scene::PackedCamera& camera, uint32_t width,
                                   uint32_t height, ResourceHandle previousDepth) {
    ResourceHandle depth = graph.createImage("surface_depth", {width, height, VK_FORMAT_R32_UINT});
    ResourceHandle triangle = graph.createImage("surface_triangle", {width, height, VK_FORMAT_R32_UINT});
    SurfaceLayerImages out{graph.createImage("surface_color", {width, height, VK_FORMAT_R32G32B32A32_SFLOAT}), {}};
    graph.addPass(
        "surface_clear",
        [&](PassBuilder& b) {
            depth = b.write(depth);
            triangle = b.write(triangle);
        },
        [depth, triangle](PassContext& ctx) {
            const uint32_t noDepth[4] = {std::bit_cast<uint32_t>(kNoSurfaceDepth), 0, 0, 0};
            const uint32_t noTriangle[4] = {kNoSurface, 0, 0, 0};
            ctx.image(depth).recordClear(ctx.commandBuffer(), noDepth);
            ctx.image(triangle).recordClear(ctx.commandBuffer(), noTriangle);
        });
    RasterParams params{camera,
                        {width, height, surfaces.triangleCount(), previousDepth.valid() ? kHasPrevious : 0u},
                        {rasterRowSlices(surfaces, camera, width, height), 0u, 0u, 0u}};
    addRasterPass(graph, pipelines, surfaces, params, "surface_depth", previousDepth, depth, triangle);
    params.sizes.w |= kPickMode;
    addRasterPass(graph, pipelines, surfaces, params, "surface_pick", previousDepth, depth, triangle);
    graph.addPass(
        "surface_shade",
        [&](PassBuilder& b) {
            b.read(triangle);
            out.color = b.write(out.color);
        },
        [&pipelines, &frame, &surfaces, triangle, color = out.color, width, height](PassContext& ctx) {
            gpu::BoundResource resources[] = {frame.frameBuffer(),   frame.table(),          surfaces.vertices(),
                                              surfaces.materialOf(), surfaces.materials(),   ctx.image(triangle),
                                              ctx.image(color)};
            pipelines.shade().dispatch(ctx.commandBuffer(), resources, nullptr, gpu::groupCount(width, 8),
                                       gpu::groupCount(height, 8));
        });
    out.depth = depth;
    return out;
}

ResourceHandle addRayInterval(FrameGraph& graph, const SurfacePipelines& pipelines, ResourceHandle nearDepth,
                              ResourceHandle farDepth, uint32_t width, uint32_t height) {
    ResourceHandle interval = graph.createImage("ray_interval", {width, height, VK_FORMAT_R32G32_SFLOAT});
    graph.addPass(
        "ray_interval",
        [&](PassBuilder& b) {
            if (nearDepth.valid()) b.read(nearDepth);
            if (farDepth.valid()) b.read(farDepth);
            interval = b.write(interval);
        },
        [&pipelines, nearDepth, farDepth, interval, width, height](PassContext& ctx) {
            // An absent depth is not read; the other one stands in for its binding.
            const ResourceHandle nearImage = nearDepth.valid() ? nearDepth : farDepth;
            const ResourceHandle farImage = farDepth.valid() ? farDepth : nearDepth;
            const glm::uvec4 params(width, height, nearDepth.valid(), farDepth.valid());
            gpu::BoundResource resources[] = {ctx.image(nearImage), ctx.image(farImage), ctx.image(interval)};
            pipelines.interval().dispatch(ctx.commandBuffer(), resources, &params, gpu::groupCount(width, 8),
                                          gpu::groupCount(height, 8));
        });
    return interval;
}

ResourceHandle addClearRayInterval(FrameGraph& graph, uint32_t width, uint32_t height) {
    ResourceHandle interval = graph.createImage("ray_interval", {width, height, VK_FORMAT_R32G32_SFLOAT});
    graph.addPass(
        "ray_interval_clear", [&](PassBuilder& b) { interval = b.write(interval); },
        [interval](PassContext& ctx) {
            const float whole[4] = {0.0f, kNoSurfaceDepth, 0.0f, 0.0f};
            ctx.image(interval).recordClear(ctx.commandBuffer(), whole);
        });
    return interval;
}

ResourceHandle addSurfaceComposite(FrameGraph& graph, const SurfacePipelines& pipelines, ResourceHandle accumulation,
                                   ResourceHandle color, uint32_t width, uint32_t height) {
    graph.addPass(
        "surface_composite",
        [&](PassBuilder& b) {
            b.read(color);
            accumulation = b.modify(accumulation);
        },
        [&pipelines, accumulation, color, width, height](PassContext& ctx) {
            const glm::uvec4 params(width, height, 0u, 0u);
            gpu::BoundResource resources[] = {ctx.image(accumulation), ctx.image(color)};
            pipelines.composite().dispatch(ctx.commandBuffer(), resources, &params, gpu::groupCount(width, 8),
                                           gpu::groupCount(height, 8));
        });
    return accumulation;
}

}  // namespace facetray::volume
