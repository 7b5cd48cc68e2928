// Runs one built frame graph and reads its colour image back: what every renderer's
// renderFrame ends with.
#pragma once

#include "gpu/memory.h"
#include "graph/frame_graph.h"
#include "job/renderer.h"

namespace facetray::job {

// Reference pixels (rows top to bottom) into an image, as renderFrame returns them.
void copyPixels(const std::vector<glm::vec4>& pixels, uint32_t width, uint32_t height, io::RgbaImage& image);

FrameReport runFrameGraph(graph::FrameGraph& graph, gpu::Context& context, graph::ResourcePool& pool,
                          const gpu::Image& color, bool dumpImages, io::RgbaImage& image);

}  // namespace facetray::job
