#include "lines/tensor_accumulation.h"

namespace facetray::lines {

std::vector<int32_t> accumulateTensorsFixed(const std::vector<WeightedSegment>& segments, uint32_t width, uint32_t height,
                                            bool directions) {
    const uint32_t stride = directions ? kTensorSumsWithDirections : kTensorSumsPerPixel;
    // Unsigned sums wrap as the shader's atomicAdd does; the totals fit in int32 by design.
    std::vector<uint32_t> sums(size_t(width) * height * stride, 0u);
    for (const WeightedSegment& s : segments) {
        const float dx = s.x1 - s.x0, dy = s.y1 - s.y0;
        const float length = std::sqrt(dx * dx + dy * dy);
        if (length < 1e-6f) continue;
        const float vx = dx / length, vy = dy / length;
        const float tensor[4] = {vx * vx, vx * vy, vy * vy, 1.0f};
        forEachCoveredPixel(s, width, height, [&](uint32_t x, uint32_t y, float t, float share) {
            uint32_t* pixel = &sums[(size_t(y) * width + x) * stride];
            const float weight = s.count * share;
            auto along = [t](float a, float b) { return a + t * (b - a); };
            const float focus = weight * along(s.doi0.set, s.doi1.set);
            for (int c = 0; c < 4; ++c) {
                pixel[c] += uint32_t(toFixedPoint(weight * tensor[c]));
                pixel[4 + c] += uint32_t(toFixedPoint(focus * tensor[c]));
            }
            pixel[8] += uint32_t(toFixedPoint(weight * along(s.doi0.criterion, s.doi1.criterion)));
            pixel[9] += uint32_t(toFixedPoint(weight * along(s.doi0.feature, s.doi1.feature)));
            if (!directions) return;
            const float levels[4] = {weight, weight * along(s.doi0.criterion, s.doi1.criterion),
                                     weight * along(s.doi0.feature, s.doi1.feature), focus};
            for (int k = 0; k < 4; ++k) {
                pixel[10 + 2 * k] += uint32_t(toFixedPoint(levels[k] * vx));
                pixel[11 + 2 * k] += uint32_t(toFixedPoint(levels[k] * vy));
            }
        });
    }
    return std::vector<int32_t>(sums.begin(), sums.end());
}

TensorImages tensorImagesFromFixed(const std::vector<int32_t>& sums, uint32_t width, uint32_t height, bool directions) {
    const uint32_t stride = directions ? kTensorSumsWithDirections : kTensorSumsPerPixel;
    TensorImages images{FloatImage(width, height, 4), FloatImage(width, height, 4), FloatImage(width, height, 4),
                        directions ? FloatImage(width, height, 8) : FloatImage()};
    for (size_t p = 0; p < images.context.pixelCount(); ++p) {
        const int32_t* pixel = &sums[stride * p];
        auto value = [&](int c) { return float(pixel[c]) / kTensorFixedPointScale; };
        for (int c = 0; c < 4; ++c) {
            images.context.values[4 * p + c] = value(c);
            images.focus.values[4 * p + c] = value(4 + c);
        }
        const float doi[4] = {value(8), value(9), value(7), value(3)};
        for (int c = 0; c < 4; ++c) images.doi.values[4 * p + c] = doi[c];
        if (directions)
            for (int c = 0; c < 8; ++c) images.directions.values[8 * p + c] = value(10 + c);
    }
    return images;
}

TensorImages accumulateTensors(const std::vector<WeightedSegment>& segments, uint32_t width, uint32_t height, bool directions) {
    return tensorImagesFromFixed(accumulateTensorsFixed(segments, width, height, directions), width, height, directions);
}

FloatImage blendTensors(const TensorImages& images, float bContext, float bFocus) {
    FloatImage out(images.context.width, images.context.height, 4);
    const float norm = 1.0f / (bContext + bFocus);
    for (size_t i = 0; i < out.values.size(); ++i)
        out.values[i] = (bContext * images.context.values[i] + bFocus * images.focus.values[i]) * norm;
    return out;
}

}  // namespace facetray::lines
