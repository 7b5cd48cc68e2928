#include "volume/splat_overview.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "scene/transfer_function.h"

namespace facetray::volume {

namespace {

struct Projected {
    glm::vec2 pixel;
    float depth;        // the sort key
    float pixelsPerUnit; // screen size of one world unit at the centre
};

// Pixel coordinates of p as the rays see them (camera.h: pixel centres at i + 0.5); false
// behind the eye.
bool project(const scene::PackedCamera& camera, const glm::vec3& p, Projected& out) {
    const glm::vec3 q = p - glm::vec3(camera.eye);
    const glm::vec3 dx(camera.pixel_dx), dy(camera.pixel_dy);
    const float along = glm::dot(q, glm::vec3(camera.forward));
    const bool orthographic = camera.eye.w != 0.0f;
    if (!orthographic && !(along > 0.0f)) return false;
    const glm::vec3 onPlane = orthographic ? q - glm::vec3(camera.corner) : q / along - glm::vec3(camera.corner);
    out.pixel = {glm::dot(onPlane, dx) / glm::dot(dx, dx), glm::dot(onPlane, dy) / glm::dot(dy, dy)};
    out.depth = orthographic ? along : glm::length(q);
    out.pixelsPerUnit = 1.0f / (glm::length(dx) * (orthographic ? 1.0f : along));
    return true;
}

}  // namespace

SplatBins binSplats(const SplatCells& cells, const scene::PackedCamera& camera, uint32_t width, uint32_t height,
                    float radiusScale) {
    SplatBins bins;
    bins.width = width;
    bins.height = height;
    bins.tilesX = (width + kSplatTileSize - 1) / kSplatTileSize;
    bins.tilesY = (height + kSplatTileSize - 1) / kSplatTileSize;
    struct Visible {
        float depth;
        uint32_t cell;
        glm::vec4 screen;
    };
    std::vector<Visible> visible;
    visible.reserve(cells.centres.size());
    for (uint32_t c = 0; c < cells.centres.size(); ++c) {
        Projected p;
        if (!project(camera, cells.centres[c], p)) continue;
        const float radius = radiusScale * cells.radii[c];
        const float sigma = std::max(kSplatSigmaPerRadius * radius * p.pixelsPerUnit, kSplatMinSigma);
        const float reach = kSplatCutoffSigmas * sigma;
        if (p.pixel.x + reach < 0.0f || p.pixel.y + reach < 0.0f || p.pixel.x - reach > float(width) ||
            p.pixel.y - reach > float(height))
            continue;
        visible.push_back({p.depth, c, glm::vec4(p.pixel, sigma, 2.0f * radius)});
    }
    std::sort(visible.begin(), visible.end(),
              [](const Visible& a, const Visible& b) { return a.depth < b.depth || (a.depth == b.depth && a.cell < b.cell); });
    for (const Visible& v : visible) {
        bins.screen.push_back(v.screen);
        bins.cell.push_back(v.cell);
    }
    // The tiles each splat's cut-off square touches, counted, then filled in sorted order.
    auto tileRange = [&](const glm::vec4& s, glm::ivec2& lo, glm::ivec2& hi) {
        const float reach = kSplatCutoffSigmas * s.z;
        lo = glm::max(glm::ivec2(glm::floor((glm::vec2(s) - reach) / float(kSplatTileSize))), glm::ivec2(0));
        hi = glm::min(glm::ivec2(glm::floor((glm::vec2(s) + reach) / float(kSplatTileSize))),
                      glm::ivec2(bins.tilesX - 1, bins.tilesY - 1));
    };
    const size_t tiles = size_t(bins.tilesX) * bins.tilesY;
    std::vector<uint32_t> count(tiles + 1, 0);
    for (const glm::vec4& s : bins.screen) {
        glm::ivec2 lo, hi;
        tileRange(s, lo, hi);
        for (int ty = lo.y; ty <= hi.y; ++ty)
            for (int tx = lo.x; tx <= hi.x; ++tx) ++count[size_t(ty) * bins.tilesX + tx];
    }
    bins.tileStart.assign(tiles + 1, 0);
    std::partial_sum(count.begin(), count.end() - 1, bins.tileStart.begin() + 1);
    bins.tileSplats.resize(bins.tileStart.back());
    std::vector<uint32_t> fill(bins.tileStart.begin(), bins.tileStart.end() - 1);
    for (uint32_t i = 0; i < bins.screen.size(); ++i) {
        glm::ivec2 lo, hi;
        tileRange(bins.screen[i], lo, hi);
        for (int ty = lo.y; ty <= hi.y; ++ty)
            for (int tx = lo.x; tx <= hi.x; ++tx) bins.tileSplats[fill[size_t(ty) * bins.tilesX + tx]++] = i;
    }
    return bins;
}

glm::vec4 splatColor(float value, float doi, float diameter, const MarchFrame& frame, std::span<const glm::vec4> table,
                     const SplatStyle& style) {
    const glm::vec4 c =
        scene::lookupTransferTable(table, scene::windowScalar(value, frame.window_and_step.x, frame.window_and_step.y));
    const float exponent = diameter * frame.window_and_step.z / frame.window_and_step.w;  // diameter / unit distance
    const float focusAlpha = 1.0f - std::pow(1.0f - std::min(c.a, 1.0f), exponent);
    const float d = std::clamp(doi, 0.0f, 1.0f);
    return glm::vec4(glm::mix(style.contextColor, glm::vec3(c), d), glm::mix(style.contextOpacity, focusAlpha, d));
}

AccumulationImage renderSplatsReference(const SplatBins& bins, std::span<const glm::vec2> values, const MarchFrame& frame,
                                        std::span<const glm::vec4> table, const SplatStyle& style) {
    AccumulationImage image(bins.width, bins.height);
    std::vector<glm::vec4> colors(bins.screen.size());
    for (size_t i = 0; i < colors.size(); ++i) {
        const glm::vec2 v = values[bins.cell[i]];
        colors[i] = splatColor(v.x, v.y, bins.screen[i].w, frame, table, style);
    }
    const float termination = frame.background_and_termination.w;
    for (uint32_t y = 0; y < bins.height; ++y)
        for (uint32_t x = 0; x < bins.width; ++x) {
            const size_t tile = size_t(y / kSplatTileSize) * bins.tilesX + x / kSplatTileSize;
            const glm::vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
            glm::vec3 color(0.0f);
            float transmittance = 1.0f;
            for (uint32_t k = bins.tileStart[tile]; k < bins.tileStart[tile + 1] && transmittance >= termination; ++k) {
                const uint32_t i = bins.tileSplats[k];
                const glm::vec4& s = bins.screen[i];
                const glm::vec2 d = centre - glm::vec2(s);
                const float r2 = glm::dot(d, d) / (s.z * s.z);
                if (r2 > kSplatCutoffSigmas * kSplatCutoffSigmas) continue;
                const float alpha = colors[i].a * std::exp(-0.5f * r2);
                color += transmittance * alpha * glm::vec3(colors[i]);
                transmittance *= 1.0f - alpha;
            }
            image.at(x, y) = glm::vec4(color, 1.0f - transmittance);
        }
    return image;
}

}  // namespace facetray::volume
