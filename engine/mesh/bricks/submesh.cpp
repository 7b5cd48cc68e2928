#include "mesh/bricks/submesh.h"

#include <algorithm>

namespace facetray::mesh::bricks {

Submesh extractSubmesh(const Mesh& mesh, const CellFaces& cellFaces, std::span<const uint32_t> cells) {
    Submesh sub;
    sub.mesh.sourceName = mesh.sourceName;
    sub.mesh.cellCount = static_cast<uint32_t>(cells.size());
    sub.globalCells.assign(cells.begin(), cells.end());

    std::vector<int32_t> localCell(mesh.cellCount, kNoCell);
    for (uint32_t i = 0; i < cells.size(); ++i) localCell[cells[i]] = static_cast<int32_t>(i);
    auto findCell = [&](int32_t global) { return global == kNoCell ? kNoCell : localCell[global]; };

    // Each face once: a face shared by two chosen cells is met twice; keep it at its owner.
    // Reserving for every face of every cell (an upper bound) avoids regrowing large arrays.
    size_t faceBound = 0;
    for (uint32_t c : cells) faceBound += cellFaces.count(c);
    const double verticesPerFace = static_cast<double>(mesh.faceVertices.size()) / std::max(1u, mesh.faceCount());
    sub.mesh.owner.reserve(faceBound);
    sub.mesh.neighbour.reserve(faceBound);
    sub.mesh.faceOffsets.reserve(faceBound + 1);
    sub.mesh.faceVertices.reserve(static_cast<size_t>(verticesPerFace * static_cast<double>(faceBound)));
    sub.globalFaces.reserve(faceBound);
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
    std::vector<uint32_t> localPoint(mesh.points.size(), 0);
    for (uint32_t v : sub.mesh.faceVertices) localPoint[v] = 1;
    for (uint32_t p = 0; p < mesh.points.size(); ++p)
        if (localPoint[p]) {
            localPoint[p] = static_cast<uint32_t>(sub.globalPoints.size());
            sub.globalPoints.push_back(p);
        }
    for (uint32_t& v : sub.mesh.faceVertices) v = localPoint[v];
    sub.mesh.points.reserve(sub.globalPoints.size());
    for (uint32_t p : sub.globalPoints) sub.mesh.points.push_back(mesh.points[p]);
    return sub;
}

}  // namespace facetray::mesh::bricks
