#include "mesh/tsfsl/packed.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "mesh/geometry.h"
#include "mesh/mesh_error.h"
#include "mesh/tsfsl/layout.h"

namespace facetray::mesh::tsfsl {
namespace {

uint32_t dataSize(uint32_t vertexCount) {
    return vertexCount <= kMaxPlainVertices ? vertexCount : vertexCount + kFanExtraWords;
}

// Per cell, the faces it lies behind, in the order the cycle visits them after the sequence.
CellFaces facesBehindEachCell(const FaceSequences& s, const CellFaces& cellFaces, uint32_t cellCount) {
    CellFaces behind;
    behind.offsets.assign(cellCount + 1, 0);
    for (uint32_t c = 0; c < cellCount; ++c) {
        uint32_t count = 0;
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1]; ++k)
            count += s.backCell[cellFaces.faces[k]] == static_cast<int32_t>(c) ? 1 : 0;
        behind.offsets[c + 1] = behind.offsets[c] + count;
    }
    behind.faces.reserve(behind.offsets.back());
    for (uint32_t c = 0; c < cellCount; ++c)
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1]; ++k)
            if (s.backCell[cellFaces.faces[k]] == static_cast<int32_t>(c)) behind.faces.push_back(cellFaces.faces[k]);
    return behind;
}

void layOutAddresses(const Mesh& mesh, const FaceSequences& s, PackedTsfsl& p) {
    p.faceAddress.assign(mesh.faceCount(), 0);
    p.cellAddress.assign(mesh.cellCount, 0);
    uint64_t cursor = 0;
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        p.cellAddress[c] = static_cast<uint32_t>(cursor);
        for (uint32_t k = s.offsets[c]; k < s.offsets[c + 1]; ++k) {
            const uint32_t f = s.faces[k];
            const uint32_t n = mesh.faceSize(f);
            if (n > kMaxFanRing)
                throw MeshError(mesh.sourceName + ": face " + std::to_string(f) + " has " + std::to_string(n) +
                                " vertices; the packed TSFSL layout holds at most " + std::to_string(kMaxFanRing) +
                                ".");
            p.faceAddress[f] = static_cast<uint32_t>(cursor);
            cursor += 1 + dataSize(n);
        }
        cursor += 2;  // terminator and cell index
        if (cursor > kMaxAddress)
            throw MeshError(mesh.sourceName + ": the TSFSL array needs more than " + std::to_string(kMaxAddress) +
                            " words, beyond the 24-bit link range; use smaller bricks.");
    }
    p.words.assign(cursor, 0);
}

void appendPoints(const Mesh& mesh, PackedTsfsl& p) {
    p.pointCount = static_cast<uint32_t>(mesh.points.size());
    p.vertices.reserve(3 * mesh.points.size());
    for (const glm::dvec3& q : mesh.points) {
        p.vertices.push_back(static_cast<float>(q.x));
        p.vertices.push_back(static_cast<float>(q.y));
        p.vertices.push_back(static_cast<float>(q.z));
    }
}

glm::dvec3 storedVertex(const PackedTsfsl& p, uint32_t v) {
    return {p.vertices[3 * v], p.vertices[3 * v + 1], p.vertices[3 * v + 2]};
}

// Appends the face's centroid (the fan apex the mesh geometry uses, so the fan surface is
// the one cell volumes are measured on) and returns its index and the squared radius of the
// bounding sphere about it, from the float positions the renderer reads, rounded up.
std::pair<uint32_t, float> appendCentroid(const Mesh& mesh, uint32_t f, PackedTsfsl& p) {
    const glm::vec3 centroid(faceCentroid(mesh, f));
    double radiusSquared = 0.0;
    for (const uint32_t* v = mesh.faceBegin(f); v != mesh.faceBegin(f) + mesh.faceSize(f); ++v) {
        const glm::dvec3 d = storedVertex(p, *v) - glm::dvec3(centroid);
        radiusSquared = std::max(radiusSquared, glm::dot(d, d));
    }
    const uint32_t index = p.vertexCount();
    p.vertices.insert(p.vertices.end(), {centroid.x, centroid.y, centroid.z});
    ++p.centroidCount;
    return {index, std::nextafter(static_cast<float>(radiusSquared), std::numeric_limits<float>::infinity())};
}

void writeVertexData(const Mesh& mesh, const FaceSequences& s, uint32_t f, PackedTsfsl& p) {
    const uint32_t n = mesh.faceSize(f);
    std::vector<uint32_t> ring(mesh.faceBegin(f), mesh.faceBegin(f) + n);
    if (s.reversed[f]) std::reverse(ring.begin(), ring.end());
    uint32_t* out = p.words.data() + p.faceAddress[f] + 1;
    if (n > kMaxPlainVertices) {
        const auto [centroid, radiusSquared] = appendCentroid(mesh, f, p);
        *out++ = centroid;
        *out++ = std::bit_cast<uint32_t>(radiusSquared);
    }
    std::copy(ring.begin(), ring.end(), out);
}

// Links of one cell's cycle: its sequence s_1..s_m (read in memory order), then the faces it
// lies behind a_1..a_k joined by their back links, and back to s_1.
void writeCellLinks(const Mesh& mesh, const FaceSequences& s, const CellFaces& behind, uint32_t c, PackedTsfsl& p) {
    const uint32_t first = p.faceAddress[s.faces[s.offsets[c]]];
    const uint32_t lastFace = s.faces[s.offsets[c + 1] - 1];
    const uint32_t terminator = p.faceAddress[lastFace] + 1 + dataSize(mesh.faceSize(lastFace));
    const uint32_t behindBegin = behind.offsets[c], behindEnd = behind.offsets[c + 1];
    p.words[terminator] = behindBegin == behindEnd ? encodeTerminator(first, true)
                                                   : encodeTerminator(p.faceAddress[behind.faces[behindBegin]], false);
    p.words[terminator + 1] = c;
    for (uint32_t k = behindBegin; k < behindEnd; ++k) {
        const uint32_t f = behind.faces[k];
        const bool lastBehind = k + 1 == behindEnd;
        const uint32_t link = lastBehind ? first : p.faceAddress[behind.faces[k + 1]];
        uint32_t& header = p.words[p.faceAddress[f]];
        header = (header & ~(kLinkMask | kFlagBit)) | encodeHeader(link, 0, lastBehind, false);
    }
}

}  // namespace

PackedTsfsl packTsfsl(const Mesh& mesh, const FaceSequences& s, const CellFaces& cellFaces) {
    PackedTsfsl p;
    layOutAddresses(mesh, s, p);
    appendPoints(mesh, p);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        for (uint32_t k = s.offsets[c]; k < s.offsets[c + 1]; ++k) {
            const uint32_t f = s.faces[k];
            const bool last = k + 1 == s.offsets[c + 1];
            // The back link is filled in by the cell behind; faces without one keep kNoLink.
            p.words[p.faceAddress[f]] = encodeHeader(kNoLink, dataSize(mesh.faceSize(f)), false, last);
            writeVertexData(mesh, s, f, p);
        }
    }
    const CellFaces behind = facesBehindEachCell(s, cellFaces, mesh.cellCount);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) writeCellLinks(mesh, s, behind, c, p);
    return p;
}

PackedTsfsl buildTsfsl(const Mesh& mesh) {
    const CellFaces cellFaces = CellFaces::build(mesh);
    return packTsfsl(mesh, buildFaceSequences(mesh, cellFaces), cellFaces);
}

}  // namespace facetray::mesh::tsfsl
