// The packed 32-bit TSFSL word layout (thesis §2.4.3.1), shared by the C++ traversal and,
// through docs/tsfsl-layout.md, by the GPU shaders. Everything a reader needs to decode a
// brick's word array is in this file.
//
// Face record at address a (a is the address of its header word):
//   words[a]              header: back link (bits 0-23), data size (bits 24-29),
//                         back flag (bit 30), last-in-sequence flag (bit 31)
//   words[a+1 .. a+size]  vertex data: 3 or 4 vertex indices, or for a fan face
//                         [centroid index, radius^2 as float bits, ring indices...]
// After the last face of a sequence (last flag set), at t = a + 1 + size:
//   words[t]              terminator: front link (bits 0-23), front flag (bit 30)
//   words[t+1]            the local cell index of the sequence's cell
// A link is the header address of the next face of the cell; its flag is 1 when that cell
// lies in front of the linked face (the face is in the cell's own sequence), 0 when behind.
#pragma once

#include <cstdint>

namespace facetray::mesh::tsfsl {

inline constexpr uint32_t kLinkBits = 24;
inline constexpr uint32_t kLinkMask = (1u << kLinkBits) - 1;
// Back link of a face that has no cell behind it within the brick (mesh boundary or a
// neighbour outside the brick's submesh).
inline constexpr uint32_t kNoLink = kLinkMask;
// Largest address a link can hold; kNoLink is reserved.
inline constexpr uint32_t kMaxAddress = kLinkMask - 1;

inline constexpr uint32_t kSizeShift = 24;
inline constexpr uint32_t kSizeMask = 0x3Fu;
inline constexpr uint32_t kFlagBit = 1u << 30;  // back flag in headers, front flag in terminators
inline constexpr uint32_t kLastBit = 1u << 31;

// Faces with more vertices than this are stored as a fan around their centroid.
inline constexpr uint32_t kMaxPlainVertices = 4;
// Fan data: centroid index, radius^2 and the ring; the 6-bit size bounds the ring.
inline constexpr uint32_t kFanExtraWords = 2;
inline constexpr uint32_t kMaxFanRing = kSizeMask - kFanExtraWords;

constexpr uint32_t encodeHeader(uint32_t backLink, uint32_t size, bool backFlag, bool last) {
    return (backLink & kLinkMask) | (size << kSizeShift) | (backFlag ? kFlagBit : 0u) | (last ? kLastBit : 0u);
}
constexpr uint32_t encodeTerminator(uint32_t frontLink, bool frontFlag) {
    return (frontLink & kLinkMask) | (frontFlag ? kFlagBit : 0u);
}

constexpr uint32_t linkOf(uint32_t word) { return word & kLinkMask; }
constexpr bool flagOf(uint32_t word) { return (word & kFlagBit) != 0; }
constexpr uint32_t sizeOf(uint32_t header) { return (header >> kSizeShift) & kSizeMask; }
constexpr bool isLast(uint32_t header) { return (header & kLastBit) != 0; }
constexpr bool isFan(uint32_t header) { return sizeOf(header) > kMaxPlainVertices; }
// Address of the word after a face record: the next header, or the terminator if last.
constexpr uint32_t afterFace(uint32_t address, uint32_t header) { return address + 1 + sizeOf(header); }

// Submesh boundary face list entry (one word per face a ray can enter the brick through):
// header address (bits 0-23), the flag a ray entering there starts with (bit 30), and
// bit 31 set when the face lies on the mesh boundary (clear: the neighbour is in another brick).
inline constexpr uint32_t kOnMeshBoundaryBit = 1u << 31;
constexpr uint32_t encodeBoundaryEntry(uint32_t address, bool startFlag, bool onMeshBoundary) {
    return (address & kLinkMask) | (startFlag ? kFlagBit : 0u) | (onMeshBoundary ? kOnMeshBoundaryBit : 0u);
}
constexpr bool onMeshBoundary(uint32_t entry) { return (entry & kOnMeshBoundaryBit) != 0; }

}  // namespace facetray::mesh::tsfsl
