#include "mesh/tsfsl/tetrahedron_table.h"

#include <algorithm>

#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/traversal.h"

namespace facetray::mesh::tsfsl {

std::vector<uint32_t> tetrahedronTable(std::span<const uint32_t> words, std::span<const uint32_t> cellAddress) {
    if (cellAddress.empty() || !everyCellIsTetrahedron(words, cellAddress)) return {};
    std::vector<uint32_t> table(cellAddress.size() * kTetrahedronTableWords);
    for (size_t c = 0; c < cellAddress.size(); ++c) {
        uint32_t* vertices = table.data() + c * kTetrahedronTableWords;
        uint32_t* across = vertices + 4;
        auto notIn = [](const uint32_t* set, size_t count) {
            return [=](uint32_t v) { return std::find(set, set + count, v) == set + count; };
        };
        const std::vector<FaceRef> faces = facesOfCell(words, {cellAddress[c], true});
        // The vertices of the first face, then the one the second adds: each face leaves out one.
        const uint32_t* first = words.data() + faces[0].address + 1;
        std::copy(first, first + 3, vertices);
        const uint32_t* second = words.data() + faces[1].address + 1;
        vertices[3] = *std::find_if(second, second + 3, notIn(vertices, 3));
        for (const FaceRef& face : faces) {
            const uint32_t* v = words.data() + face.address + 1;
            const size_t k = std::find_if(vertices, vertices + 4, notIn(v, 3)) - vertices;
            const std::optional<FaceRef> behind = stepAcross(words, face);
            across[k] = behind ? cellIndexOf(words, *behind)
                               : kAcrossBoundaryBit | face.address | (face.cellInFront ? kFlagBit : 0u);
        }
    }
    return table;
}

uint32_t acrossFace(std::span<const uint32_t> table, uint32_t cell, uint32_t opposite) {
    const uint32_t* vertices = table.data() + size_t(cell) * kTetrahedronTableWords;
    const uint32_t k = vertices[0] == opposite ? 0u : vertices[1] == opposite ? 1u : vertices[2] == opposite ? 2u : 3u;
    return vertices[4 + k];
}

uint32_t vertexOppositeFace(std::span<const uint32_t> table, uint32_t cell, uint32_t a, uint32_t b, uint32_t c) {
    const uint32_t* v = table.data() + size_t(cell) * kTetrahedronTableWords;
    return v[0] + v[1] + v[2] + v[3] - a - b - c;
}

}  // namespace facetray::mesh::tsfsl
