#include "mesh/tsfsl/traversal.h"

#include <algorithm>
#include <array>
#include <bit>
#include <stdexcept>
#include <string>

#include "mesh/tsfsl/layout.h"

namespace facetray::mesh::tsfsl {

FaceRef nextFaceOfCell(std::span<const uint32_t> words, FaceRef current) {
    const uint32_t header = words[current.address];
    if (!current.cellInFront) return {linkOf(header), flagOf(header)};
    const uint32_t after = afterFace(current.address, header);
    if (!isLast(header)) return {after, true};
    const uint32_t terminator = words[after];
    return {linkOf(terminator), flagOf(terminator)};
}

std::vector<FaceRef> facesOfCell(std::span<const uint32_t> words, FaceRef start) {
    std::vector<FaceRef> faces;
    FaceRef current = start;
    do {
        if (current.address >= words.size() || faces.size() >= words.size())
            throw std::runtime_error("TSFSL array: the face cycle from address " + std::to_string(start.address) +
                                     " does not close.");
        faces.push_back(current);
        current = nextFaceOfCell(words, current);
    } while (current.address != start.address);
    return faces;
}

std::optional<FaceRef> stepAcross(std::span<const uint32_t> words, FaceRef face) {
    if (face.cellInFront && linkOf(words[face.address]) == kNoLink) return std::nullopt;
    return FaceRef{face.address, !face.cellInFront};
}

uint32_t cellIndexOf(std::span<const uint32_t> words, FaceRef face) {
    // Back links lead into the cell's sequence; the sequence runs forward to its terminator.
    uint32_t steps = 0;
    while (!face.cellInFront) {
        if (++steps > words.size())
            throw std::runtime_error("TSFSL array: no sequence found from address " + std::to_string(face.address) +
                                     ".");
        face = nextFaceOfCell(words, face);
    }
    uint32_t address = face.address;
    while (!isLast(words[address])) address = afterFace(address, words[address]);
    return words[afterFace(address, words[address]) + 1];
}

FaceGeometry faceGeometry(std::span<const uint32_t> words, uint32_t address) {
    const uint32_t header = words[address];
    const uint32_t size = sizeOf(header);
    const uint32_t* data = words.data() + address + 1;
    if (size <= kMaxPlainVertices) return {std::span<const uint32_t>(data, size), false, 0, 0.0f};
    return {std::span<const uint32_t>(data + kFanExtraWords, size - kFanExtraWords), true, data[0],
            std::bit_cast<float>(data[1])};
}

bool everyCellIsTetrahedron(std::span<const uint32_t> words, std::span<const uint32_t> cellAddress) {
    for (const uint32_t start : cellAddress) {
        std::array<uint32_t, 12> corners{};
        FaceRef face{start, true};
        for (uint32_t k = 0; k < 4; ++k) {
            if (face.address >= words.size() || sizeOf(words[face.address]) != 3 || face.address + 3 >= words.size())
                return false;
            const uint32_t* v = words.data() + face.address + 1;
            if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) return false;
            std::copy(v, v + 3, corners.begin() + 3 * k);
            face = nextFaceOfCell(words, face);
        }
        if (face.address != start) return false;
        std::sort(corners.begin(), corners.end());
        if (std::unique(corners.begin(), corners.end()) - corners.begin() != 4) return false;
    }
    return true;
}

}  // namespace facetray::mesh::tsfsl
