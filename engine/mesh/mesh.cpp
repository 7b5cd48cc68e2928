#include "mesh/mesh.h"

#include <algorithm>

namespace facetray::mesh {

CellFaces CellFaces::build(const Mesh& mesh) {
    CellFaces result;
    result.offsets.assign(mesh.cellCount + 1, 0);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        ++result.offsets[mesh.owner[f] + 1];
        if (mesh.neighbour[f] != kNoCell) ++result.offsets[mesh.neighbour[f] + 1];
    }
    for (uint32_t c = 0; c < mesh.cellCount; ++c) result.offsets[c + 1] += result.offsets[c];
    result.faces.resize(result.offsets.back());
    std::vector<uint32_t> cursor(result.offsets.begin(), result.offsets.end() - 1);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        result.faces[cursor[mesh.owner[f]]++] = f;
        if (mesh.neighbour[f] != kNoCell) result.faces[cursor[mesh.neighbour[f]]++] = f;
    }
    return result;
}

void Bounds::extend(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}

Bounds meshBounds(const Mesh& mesh) {
    Bounds b;
    for (const glm::dvec3& p : mesh.points) b.extend(p);
    return b;
}

}  // namespace facetray::mesh
