// Per-cell signed volumes by the divergence theorem, computed independently of the
// library's geometry code: each face fanned around its vertex average, counted positive
// for its owner (outward as stored) and negative for its neighbour. A cell whose faces
// point outward gets a positive volume.
#pragma once

#include <vector>

#include "mesh/mesh.h"

namespace facetray::testing {

inline std::vector<double> signedCellVolumes(const mesh::Mesh& mesh) {
    std::vector<double> volumes(mesh.cellCount, 0.0);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        const uint32_t* v = mesh.faceBegin(f);
        const uint32_t n = mesh.faceSize(f);
        glm::dvec3 c(0.0);
        for (uint32_t k = 0; k < n; ++k) c += mesh.points[v[k]];
        c /= double(n);
        double sixV = 0.0;
        for (uint32_t k = 0; k < n; ++k) sixV += glm::dot(c, glm::cross(mesh.points[v[k]], mesh.points[v[(k + 1) % n]]));
        volumes[mesh.owner[f]] += sixV / 6.0;
        if (mesh.neighbour[f] != mesh::kNoCell) volumes[mesh.neighbour[f]] -= sixV / 6.0;
    }
    return volumes;
}

}  // namespace facetray::testing
