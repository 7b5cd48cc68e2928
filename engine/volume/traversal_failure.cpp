#include "volume/traversal_failure.h"

#include <bit>
#include <cstdio>
#include <stdexcept>

#include "volume/unstructured_params.h"

namespace facetray::volume {

namespace {

// Words 0-14 fixed fields, then the recent faces, then the accumulation.
constexpr uint32_t kRecentWord = 15;
constexpr uint32_t kAccumulationWord = kRecentWord + kRecentFaces;

std::string hex(uint32_t w) {
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", w);
    return text;
}

// "v (0xbits)", the float in full precision and its bits.
std::string floatText(float v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.9g (0x%08x)", double(v), std::bit_cast<uint32_t>(v));
    return text;
}

std::string vectorText(std::span<const float> v) {
    std::string s = "(";
    for (size_t i = 0; i < v.size(); ++i) s.append(i ? ", " : "").append(floatText(v[i]));
    return s + ")";
}

}  // namespace

std::array<uint32_t, kTraversalFailureWords> toWords(const TraversalFailure& f) {
    std::array<uint32_t, kTraversalFailureWords> w{};
    w[0] = f.pixelX | (f.pixelY << 16);
    w[1] = f.marker;
    w[2] = f.steps;
    w[3] = f.entryFace;
    w[4] = f.entryDepth;
    for (int a = 0; a < 3; ++a) {
        w[5 + a] = std::bit_cast<uint32_t>(f.origin[a]);
        w[8 + a] = std::bit_cast<uint32_t>(f.direction[a]);
    }
    w[11] = std::bit_cast<uint32_t>(f.interval.x);
    w[12] = std::bit_cast<uint32_t>(f.interval.y);
    w[13] = std::bit_cast<uint32_t>(f.tCurrent);
    w[14] = f.cell;
    for (uint32_t i = 0; i < kRecentFaces; ++i) w[kRecentWord + i] = f.recent[i];
    for (int c = 0; c < 4; ++c) w[kAccumulationWord + c] = std::bit_cast<uint32_t>(f.accumulation[c]);
    return w;
}

TraversalFailure traversalFailureFromWords(std::span<const uint32_t> w) {
    if (w.size() != kTraversalFailureWords)
        throw std::invalid_argument("a traversal failure record has " + std::to_string(kTraversalFailureWords) +
                                    " words, not " + std::to_string(w.size()));
    TraversalFailure f;
    f.pixelX = w[0] & 0xFFFFu;
    f.pixelY = w[0] >> 16;
    f.marker = w[1];
    f.steps = w[2];
    f.entryFace = w[3];
    f.entryDepth = w[4];
    for (int a = 0; a < 3; ++a) {
        f.origin[a] = std::bit_cast<float>(w[5 + a]);
        f.direction[a] = std::bit_cast<float>(w[8 + a]);
    }
    f.interval = {std::bit_cast<float>(w[11]), std::bit_cast<float>(w[12])};
    f.tCurrent = std::bit_cast<float>(w[13]);
    f.cell = w[14];
    for (uint32_t i = 0; i < kRecentFaces; ++i) f.recent[i] = w[kRecentWord + i];
    for (int c = 0; c < 4; ++c) f.accumulation[c] = std::bit_cast<float>(w[kAccumulationWord + c]);
    return f;
}

std::string describe(const TraversalFailure& f) {
    std::string s = "pixel (" + std::to_string(f.pixelX) + ", " + std::to_string(f.pixelY) + "): " +
                    (f.marker == kStepLimitExceeded ? "the step limit exceeded"
                     : f.marker == kLoopCut          ? "the shader's loops cut short by the driver"
                                                     : "no exit face found") + " after " +
                    std::to_string(f.steps) + " steps, in " +
                    ((f.cell & kTetrahedronCellBit) != 0u ? "tetrahedron " + std::to_string(f.cell & ~kTetrahedronCellBit)
                                                          : "the cell of face " + hex(f.cell)) +
                    " at t " +
                    floatText(f.tCurrent) + "; ray origin " + vectorText({&f.origin.x, 3}) + ", direction " +
                    vectorText({&f.direction.x, 3}) + ", entry face " + hex(f.entryFace) + " at depth " +
                    floatText(std::bit_cast<float>(f.entryDepth)) + ", interval " + vectorText({&f.interval.x, 2}) +
                    "; the last cells entered through faces";
    for (uint32_t a : f.recent)
        if (a != kNoFace) s.append(" ").append(hex(a));
    s += "; record";
    for (uint32_t w : toWords(f)) s.append(" ").append(hex(w));
    return s;
}

}  // namespace facetray::volume
