// Counts, per brick and depth layer, the rays whose TSFSL traversal failed (the failure
// markers of unstructured_params.h in exit_depth), into a small buffer the host reads after
// the frame: a corrupt array or a traversal fault is reported with its brick, not drawn.
// It also marks the tiles of the rays that go on to the next layer (a finite exit depth),
// where that layer's ray setup looks (ray_setup.glsl), and flags whether any does, so that
// the ray setup of a layer no ray reaches dispatches nothing (ray_setup_arguments.comp).
#pragma once

#include <cstdint>
#include <span>

#include "gpu/compute_pipeline.h"
#include "graph/frame_graph.h"
#include "scene/camera.h"
#include "volume/ray_setup_reference.h"
#include "volume/traversal_failure.h"

namespace facetray::volume {

// Words per brick and layer (slot) in the failures buffer: failed rays, of them step limits
// exceeded, one failed pixel (x | y << 16), failed rays the traversal offered to record
// (written by unstructured_traverse.comp), then from kTraversalRecordWord the first of those
// rays' TraversalFailure (toWords), and last, of the failed rays those whose loops the driver
// cut (kLoopCut).
inline constexpr uint32_t kTraversalCheckWords = 32;
inline constexpr uint32_t kTraversalRecordWord = 4;
inline constexpr uint32_t kTraversalLoopCutWord = kTraversalCheckWords - 1;
static_assert(kTraversalRecordWord + kTraversalFailureWords <= kTraversalLoopCutWord);

class TraversalCheckPipeline {
public:
    explicit TraversalCheckPipeline(gpu::Context& context);
    const gpu::ComputePipeline& pipeline() const { return pipeline_; }
    const gpu::ComputePipeline& probe() const { return probe_; }

private:
    gpu::ComputePipeline pipeline_;
    gpu::ComputePipeline probe_;
};

// "clear_traversal_failures": zeroes the counters; returns the cleared handle.
graph::ResourceHandle addClearTraversalFailures(graph::FrameGraph& graph, graph::ResourceHandle failures);

// Pixels per side of a tile of nextLayerTiles.
inline constexpr uint32_t kLayerTileSize = 8;

struct TraversalCheckImages {
    graph::ResourceHandle failures;
    // r32ui, ceil(width / kLayerTileSize) x ceil(height / kLayerTileSize): nonzero where a
    // pixel of the tile has a finite exit depth (a transient of the graph).
    graph::ResourceHandle nextLayerTiles;
    // One uint32 (a transient buffer): nonzero where any pixel has a finite exit depth.
    graph::ResourceHandle nextLayerRays;
};

// "clear_next_layer_tiles" and "check_traversal": adds the failed rays of one exit_depth
// image of width x height, within the rectangle its traversal dispatched, to the words of
// `slot`, marks the tiles of the rays that go on and flags whether any does.
TraversalCheckImages addTraversalCheck(graph::FrameGraph& graph, const TraversalCheckPipeline& pipeline,
                                       graph::ResourceHandle exitDepth, graph::ResourceHandle failures, uint32_t slot,
                                       const PixelRect& rect, uint32_t width, uint32_t height);

// "clear_depth_layer_probes": zeroes the per-brick counts of addDepthLayerProbe.
graph::ResourceHandle addClearDepthLayerProbes(graph::FrameGraph& graph, graph::ResourceHandle raysPastLastLayer);

// "depth_layer_probe": after a brick's last depth layer, adds the rays that the ray setup
// of one more (entryFace, entryDepth) would start to word `brick` of raysPastLastLayer (one
// uint32 per brick, cleared by addClearDepthLayerProbes): startsLayer of unstructured_traversal.h, with the
// brick's box and the far end of each pixel's ray interval. Returns the new handle.
graph::ResourceHandle addDepthLayerProbe(graph::FrameGraph& graph, const TraversalCheckPipeline& pipeline,
                                         graph::ResourceHandle entryFace, graph::ResourceHandle entryDepth,
                                         graph::ResourceHandle interval, graph::ResourceHandle raysPastLastLayer,
                                         uint32_t brick, const SetupBox& box, const scene::PackedCamera& camera,
                                         const PixelRect& rect);

// Throws TraversalError naming the first brick and layer with failed rays, and a pixel of
// one, with its recorded state (describe) when the traversal recorded one, and counting the
// failed rays of the other bricks and layers; slots are laid out brick-major (slot = brick *
// layers + layer).
void reportTraversalFailures(std::span<const uint32_t> counters, uint32_t layers);

}  // namespace facetray::volume
