#include "io/image_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <png.h>

#include "io/atomic_file.h"

namespace facetray::io {

ImageFormat formatForPath(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".exr") return ImageFormat::Exr;
    throw std::runtime_error(path.string() + ": unknown image type '" + ext + "' (use .png or .exr)");
}

uint8_t quantise(float v) {
    if (!(v > 0.0f)) return 0;  // NaN and negatives
    return static_cast<uint8_t>(std::lround(std::min(v, 1.0f) * 255.0f));
}

namespace {

// The colour is already composited over the background, so the PNG is opaque RGB, as a
// VTK or ParaView screenshot; coverage (alpha) is kept in the EXR.
void writePng(const std::filesystem::path& path, const RgbaImage& image) {
    std::vector<uint8_t> bytes;
    bytes.reserve(image.pixels.size() / 4 * 3);
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (i % 4 != 3) bytes.push_back(quantise(image.pixels[i]));
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = image.width;
    png.height = image.height;
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, path.c_str(), 0, bytes.data(), 0, nullptr))
        throw std::runtime_error(path.string() + ": cannot write PNG: " + png.message);
}

RgbaImage readPng(const std::filesystem::path& path) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        throw std::runtime_error(path.string() + ": cannot read PNG: " + png.message);
    png.format = PNG_FORMAT_RGBA;
    std::vector<uint8_t> bytes(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, bytes.data(), 0, nullptr))
        throw std::runtime_error(path.string() + ": cannot read PNG: " + png.message);
    RgbaImage image{png.width, png.height, std::vector<float>(bytes.size())};
    std::transform(bytes.begin(), bytes.end(), image.pixels.begin(), [](uint8_t b) { return b / 255.0f; });
    return image;
}

void writeExr(const std::filesystem::path& path, uint32_t width, uint32_t height, uint32_t channels,
              const float* values) {
    static const char* rgba[] = {"R", "G", "B", "A"};
    Imf::Header header(static_cast<int>(width), static_cast<int>(height));
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    const size_t xStride = channels * sizeof(float);
    const size_t yStride = xStride * width;
    char* base = reinterpret_cast<char*>(const_cast<float*>(values));
    for (uint32_t c = 0; c < channels; ++c) {
        const char* name = channels == 1 ? "Y" : rgba[c];
        header.channels().insert(name, Imf::Channel(Imf::FLOAT));
        frame.insert(name, Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride));
    }
    try {
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(static_cast<int>(height));
    } catch (const std::exception& e) {
        throw std::runtime_error(path.string() + ": cannot write EXR: " + e.what());
    }
}

RgbaImage readExr(const std::filesystem::path& path) {
    try {
        Imf::InputFile file(path.c_str());
        Imath::Box2i window = file.header().dataWindow();
        RgbaImage image;
        image.width = static_cast<uint32_t>(window.max.x - window.min.x + 1);
        image.height = static_cast<uint32_t>(window.max.y - window.min.y + 1);
        image.pixels.assign(size_t(image.width) * image.height * 4, 0.0f);
        Imf::FrameBuffer frame;
        const size_t xStride = 4 * sizeof(float), yStride = xStride * image.width;
        char* base = reinterpret_cast<char*>(image.pixels.data()) -
                     (window.min.x * xStride + window.min.y * yStride);
        const char* names[] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c)
            frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride, 1, 1,
                                              c == 3 ? 1.0 : 0.0));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const std::exception& e) {
        throw std::runtime_error(path.string() + ": cannot read EXR: " + e.what());
    }
}

}  // namespace

void writeImage(const std::filesystem::path& path, const RgbaImage& image) {
    if (image.pixels.size() != size_t(image.width) * image.height * 4)
        throw std::invalid_argument(path.string() + ": image data does not match its size");
    ImageFormat format = formatForPath(path);
    writeAtomically(path, [&](const std::filesystem::path& temporary) {
        if (format == ImageFormat::Png)
            writePng(temporary, image);
        else
            writeExr(temporary, image.width, image.height, 4, image.pixels.data());
    });
}

RgbaImage readImage(const std::filesystem::path& path) {
    if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": no such image file");
    return formatForPath(path) == ImageFormat::Png ? readPng(path) : readExr(path);
}

void writeExrChannels(const std::filesystem::path& path, uint32_t width, uint32_t height, uint32_t channels,
                      const float* values) {
    if (channels != 1 && channels != 2 && channels != 4) throw std::invalid_argument("EXR dumps take 1, 2 or 4 channels");
    writeAtomically(path, [&](const std::filesystem::path& temporary) { writeExr(temporary, width, height, channels, values); });
}

}  // namespace facetray::io
