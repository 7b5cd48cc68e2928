// The packed TSFSL array of one mesh (or one brick's submesh) and its vertex array, in the
// layout of mesh/tsfsl/layout.h and docs/tsfsl-layout.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/tsfsl/face_sequences.h"

namespace facetray::mesh::tsfsl {

struct PackedTsfsl {
    std::vector<uint32_t> words;
    // x, y, z per vertex: the mesh's points first (same indices), then one centroid per fan
    // face (faces of more than kMaxPlainVertices vertices), in the order of the array.
    std::vector<float> vertices;
    uint32_t pointCount = 0;
    uint32_t centroidCount = 0;

    // Per mesh face: the address of its header word.
    std::vector<uint32_t> faceAddress;
    // Per cell: the header address of the first face of its sequence (start with flag 1).
    std::vector<uint32_t> cellAddress;

    uint32_t vertexCount() const { return pointCount + centroidCount; }
    size_t bytes() const { return words.size() * sizeof(uint32_t) + vertices.size() * sizeof(float); }
};

// Throws MeshError when a face has more vertices than a fan can hold, or the array
// outgrows the 24-bit address space (a brick is too big).
PackedTsfsl packTsfsl(const Mesh& mesh, const FaceSequences& sequences, const CellFaces& cellFaces);

// Face sequences and packing in one call.
PackedTsfsl buildTsfsl(const Mesh& mesh);

}  // namespace facetray::mesh::tsfsl
