// The state of one ray whose TSFSL traversal failed (a step limit or a cell without an exit),
// as shaders/comp/unstructured_traverse.comp writes it into the traversal-check buffer
// (traversal_check_pass.h) and the C++ reference (traverseRay) returns it: everything needed to
// replay exactly that ray on the host, bit for bit. The GPU's camera ray differs from the
// CPU's in its last bits, so a failure seen on the GPU is replayed from the recorded origin,
// direction, entry and interval, not from the pixel:
//   traverseRay(frame, table, brickView, {f.origin, f.direction}, f.entryFace, f.entryDepth,
//               f.accumulation, f.interval, &segments)
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include <glm/glm.hpp>

namespace facetray::volume {

// Faces the traversal remembers: the entry faces of the last cells (RecentFaces of
// unstructured_traversal.h).
inline constexpr uint32_t kRecentFaces = 8;

inline constexpr uint32_t kTetrahedronCellBit = 1u << 31;

struct TraversalFailure {
    uint32_t pixelX = 0, pixelY = 0;
    uint32_t marker = 0;  // kStepLimitExceeded, kExitNotFound or (the shader only) kLoopCut
    uint32_t steps = 0;   // cells stepped into before the failure
    uint32_t entryFace = 0, entryDepth = 0;  // the ray setup's, as traverseRay takes them
    glm::vec3 origin{0.0f}, direction{0.0f};
    glm::vec2 interval{0.0f};      // the ray interval image's (near, far), unclipped
    float tCurrent = 0.0f;         // where the ray was when it failed
    // The cell it was in: a face reference (address | flag bit), or in a brick of tetrahedra
    // past a layer's first cell kTetrahedronCellBit | its local index.
    uint32_t cell = 0;
    // Entry-face addresses of the last cells entered, newest first (0xFFFFFFFF: none).
    std::array<uint32_t, kRecentFaces> recent{};
    glm::vec4 accumulation{0.0f};  // the pixel's accumulation when the layer started
};

// The record as words (floats as their bits), in the order the shader writes them.
inline constexpr uint32_t kTraversalFailureWords = 15 + kRecentFaces + 4;
std::array<uint32_t, kTraversalFailureWords> toWords(const TraversalFailure& f);
// Throws std::invalid_argument unless there are kTraversalFailureWords words.
TraversalFailure traversalFailureFromWords(std::span<const uint32_t> words);

// One line: the failure, the ray with every float's bits, the entry, the cell and the recent
// faces, and the record's words in hex (for traversalFailureFromWords).
std::string describe(const TraversalFailure& f);

}  // namespace facetray::volume
