// RGBA float images on disk: PNG (opaque RGB, 8 bits per channel, values quantised without a
// gamma curve, as VTK and ParaView write screenshots; reading gives alpha 1) and OpenEXR
// (RGBA 32-bit float, linear, alpha = coverage), chosen by the extension. Rows are stored
// top to bottom.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace facetray::io {

struct RgbaImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> pixels;  // 4 floats per pixel, row-major, top row first

    float* at(uint32_t x, uint32_t y) { return &pixels[4 * (size_t(y) * width + x)]; }
    const float* at(uint32_t x, uint32_t y) const { return &pixels[4 * (size_t(y) * width + x)]; }
};

enum class ImageFormat { Png, Exr };

// Png for ".png", Exr for ".exr"; anything else is an error naming the path.
ImageFormat formatForPath(const std::filesystem::path& path);

// One channel as a PNG stores it (and a window shows it): [0, 1] to 0..255, no gamma curve.
uint8_t quantise(float v);

// Writes atomically (temporary file + rename).
void writeImage(const std::filesystem::path& path, const RgbaImage& image);
RgbaImage readImage(const std::filesystem::path& path);

// Float data (a dump of an R32 image, say) as an EXR with one channel "Y", two channels
// R, G or four channels R, G, B, A; channels: 1, 2 or 4.
void writeExrChannels(const std::filesystem::path& path, uint32_t width, uint32_t height, uint32_t channels,
                      const float* values);

}  // namespace facetray::io
