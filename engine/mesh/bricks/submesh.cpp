#include "mesh/bricks/submesh.h"

#include <algorithm>

namespace facetray::mesh::bricks {

Submesh extractSubmesh(const Mesh& mesh, const CellFaces& cellFaces, std::span<const uint32_t> cells) {
    Submesh sub;
    sub.mesh.sourceName = mesh.sourceName;
    sub.mesh.cellCount = static_cast<uint32_t>(cells.size());
    sub.globalCells.assign(cells.begin(), cells.end());

    // Sparse global -> local maps: sorted (global, local) pairs keep memory per brick small.
    std::vector<std::pair<uint32_t, uint32_t>> localCell;
    localCell.reserve(cells.size());
    for (uint32_t i = 0; i < cells.size(); ++i) localCell.emplace_back(cells[i], i);
    std::sort(localCell.begin(), localCell.end());
    auto findCell = [&](int32_t global) -> int32_t {
        if (global == kNoCell) return kNoCell;
        auto it = std::lower_bound(localCell.begin(), localCell.end(), std::pair<uint32_t, uint32_t>(global, 0));
        return it != localCell.end() && it->first == static_cast<uint32_t>(global) ? static_cast<int32_t>(it->second)
                                                                                    : kNoCell;
    };

    // Each face once: a face shared by two chosen cells is met twice; keep it at its owner.
    std::vector<uint32_t> vertices;
    for (uint32_t local = 0; local < cells.size(); ++local) {
        const uint32_t c = cells[local];
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1]; ++k) {
            const uint32_t f = cellFaces.faces[k];
            const int32_t owner = findCell(mesh.owner[f]);
            const int32_t neighbour = findCell(mesh.neighbour[f]);
            const bool atOwner = mesh.owner[f] == static_cast<int32_t>(c);
            if (!atOwner && owner != kNoCell) continue;  // added (or to be added) from its owner
            vertices.assign(mesh.faceBegin(f), mesh.faceBegin(f) + mesh.faceSize(f));
            if (atOwner) {
                sub.mesh.addFace(vertices.data(), mesh.faceSize(f), owner, neighbour);
            } else {
                // Owner outside: the chosen cell becomes the owner, so the normal must turn.
                std::reverse(vertices.begin(), vertices.end());
                sub.mesh.addFace(vertices.data(), mesh.faceSize(f), neighbour, kNoCell);
            }
            sub.globalFaces.push_back(f);
        }
    }

    // Points in increasing mesh order; the face vertices are rewritten to local indices.
    std::vector<uint32_t> used(sub.mesh.faceVertices);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    sub.globalPoints = used;
    for (uint32_t& v : sub.mesh.faceVertices)
        v = static_cast<uint32_t>(std::lower_bound(used.begin(), used.end(), v) - used.begin());
    sub.mesh.points.reserve(used.size());
    for (uint32_t p : used) sub.mesh.points.push_back(mesh.points[p]);
    return sub;
}

}  // namespace facetray::mesh::bricks
