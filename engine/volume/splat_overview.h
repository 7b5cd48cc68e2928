// The splat overview (thesis §4.2.2.2): every cell a Gaussian splat at its centre, sized by
// the cell, blended in visibility order; cells of no interest (DOI 0) faint and grey, selected
// ones coloured by the transfer function. Fast for browsing time steps: the visibility sort
// depends only on the camera, so a new time step only changes the splats' values.
//
// Per camera, on the CPU: binSplats projects the centres, sorts them front to back and lists
// them per 16x16-pixel tile. Per frame, on the GPU (splat_overview_pass.h) or here
// (renderSplatsReference): each pixel blends its tile's splats front to back.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "scene/camera.h"
#include "volume/march_params.h"
#include "volume/reference_marcher.h"

namespace facetray::volume {

inline constexpr uint32_t kSplatTileSize = 16;
// A splat is a Gaussian of standard deviation sigma = kSplatSigmaPerRadius * its radius in
// pixels, cut off at kSplatCutoffSigmas sigmas, and at least kSplatMinSigma pixels wide so
// that cells smaller than a pixel still show.
inline constexpr float kSplatSigmaPerRadius = 0.6f;
inline constexpr float kSplatCutoffSigmas = 2.5f;
inline constexpr float kSplatMinSigma = 0.5f;

struct SplatCells {
    std::vector<glm::vec3> centres;
    std::vector<float> radii;  // world units: the radius of a ball of the cell's volume
};

// The splats of one camera: front to back, in screen space, listed per tile.
struct SplatBins {
    uint32_t width = 0, height = 0, tilesX = 0, tilesY = 0;
    std::vector<glm::vec4> screen;    // per sorted splat: pixel x, y (centres at i + 0.5), sigma, world diameter
    std::vector<uint32_t> cell;       // per sorted splat: its cell
    std::vector<uint32_t> tileStart;  // per tile, then the total: its entries in tileSplats
    std::vector<uint32_t> tileSplats; // sorted splat indices, front to back within each tile
};

// Splats behind the eye or off screen are left out. The sort is by distance from the eye
// (perspective) or along the view direction (orthographic), ties by cell index.
SplatBins binSplats(const SplatCells& cells, const scene::PackedCamera& camera, uint32_t width, uint32_t height,
                    float radiusScale);

struct SplatStyle {
    glm::vec3 contextColor{0.6f};  // cells of DOI 0
    float contextOpacity = 0.02f;  // their peak opacity
};

// The colour (not premultiplied) and peak opacity of a splat of `value` and `doi`: the
// transfer function's colour and opacity (corrected for the splat's diameter) blended towards
// the context's by 1 - DOI.
glm::vec4 splatColor(float value, float doi, float diameter, const MarchFrame& frame, std::span<const glm::vec4> table,
                     const SplatStyle& style);

// The accumulation image (premultiplied, as the volume passes leave it): per pixel its tile's
// splats front to back, until the transparency falls below the frame's termination.
// `values` holds (scalar, DOI) per cell.
AccumulationImage renderSplatsReference(const SplatBins& bins, std::span<const glm::vec2> values, const MarchFrame& frame,
                                        std::span<const glm::vec4> table, const SplatStyle& style);

}  // namespace facetray::volume
