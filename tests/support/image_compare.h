// Tolerance-based image comparison for golden-image and GPU-versus-reference tests. On
// a mismatch the difference image (|a - b| scaled to be visible) is written next to the
// test log, so a failure can be looked at.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "io/image_file.h"

namespace facetray::testing {

struct ImageDifference {
    double maxError = 0.0;   // largest per-channel absolute difference
    double meanError = 0.0;  // mean over all channels of all pixels
    size_t pixelsOver = 0;   // pixels with some channel differing by more than the pixel tolerance
};

inline ImageDifference compareImages(const io::RgbaImage& a, const io::RgbaImage& b, double pixelTolerance) {
    ImageDifference d;
    double sum = 0.0;
    for (size_t p = 0; p < a.pixels.size() / 4; ++p) {
        double worst = 0.0;
        for (int c = 0; c < 4; ++c) {
            double e = std::abs(double(a.pixels[4 * p + c]) - double(b.pixels[4 * p + c]));
            if (std::isnan(e)) e = 1e30;
            sum += e;
            worst = std::max(worst, e);
        }
        d.maxError = std::max(d.maxError, worst);
        if (worst > pixelTolerance) ++d.pixelsOver;
    }
    d.meanError = a.pixels.empty() ? 0.0 : sum / double(a.pixels.size());
    return d;
}

inline std::filesystem::path testOutputDir() {
    std::filesystem::path dir(FACETRAY_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(dir);
    return dir;
}

// Writes `actual`, and the difference image scaled by `gain`, under the test output dir.
inline void writeDifference(const std::string& name, const io::RgbaImage& actual, const io::RgbaImage& expected,
                            double gain = 10.0) {
    io::RgbaImage diff{actual.width, actual.height, std::vector<float>(actual.pixels.size())};
    for (size_t i = 0; i < diff.pixels.size(); ++i)
        diff.pixels[i] = (i % 4 == 3) ? 1.0f : float(gain * std::abs(actual.pixels[i] - expected.pixels[i]));
    const auto dir = testOutputDir();
    io::writeImage(dir / (name + ".actual.png"), actual);
    io::writeImage(dir / (name + ".diff.png"), diff);
    std::cerr << "wrote " << (dir / (name + ".diff.png")).string() << "\n";
}

// Asserts the images match: no pixel off by more than maxError, mean below meanError.
// On failure writes the difference image.
inline void expectImagesMatch(const std::string& name, const io::RgbaImage& actual, const io::RgbaImage& expected,
                              double maxError, double meanError) {
    ASSERT_EQ(actual.width, expected.width) << name;
    ASSERT_EQ(actual.height, expected.height) << name;
    ImageDifference d = compareImages(actual, expected, maxError);
    EXPECT_LE(d.maxError, maxError) << name << ": " << d.pixelsOver << " pixels over tolerance";
    EXPECT_LE(d.meanError, meanError) << name;
    if (d.maxError > maxError || d.meanError > meanError) writeDifference(name, actual, expected);
}

}  // namespace facetray::testing
