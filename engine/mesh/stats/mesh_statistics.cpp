#include "mesh/stats/mesh_statistics.h"

#include "mesh/tsfsl/layout.h"

namespace facetray::mesh::stats {

uint32_t faceTriangles(uint32_t vertexCount) {
    return vertexCount <= tsfsl::kMaxPlainVertices ? vertexCount - 2 : vertexCount;
}

uint64_t tetEquivalent(const Mesh& mesh) {
    uint64_t tets = 0;
    for (uint32_t f = 0; f < mesh.faceCount(); ++f)
        tets += static_cast<uint64_t>(faceTriangles(mesh.faceSize(f))) * (mesh.isBoundaryFace(f) ? 1 : 2);
    return tets;
}

MeshStatistics computeStatistics(const Mesh& mesh, const bricks::BrickedMesh& bricked) {
    MeshStatistics s;
    s.cells = mesh.cellCount;
    s.faces = mesh.faceCount();
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) s.boundaryFaces += mesh.isBoundaryFace(f) ? 1 : 0;
    s.points = mesh.points.size();
    s.cellTypes = countCellTypes(mesh);
    s.maxFacesPerCell = maxFacesPerCell(mesh);
    s.maxVerticesPerFace = maxVerticesPerFace(mesh);
    s.tetEquivalent = tetEquivalent(mesh);
    s.bricks = static_cast<uint32_t>(bricked.bricks.size());
    s.cellsInBricks = bricked.cellsStored();
    s.tsfslBytes = bricked.deviceBytes();
    for (const bricks::Brick& brick : bricked.bricks) s.tetrahedronTableBytes += brick.tetrahedronTableBytes();
    if (s.cells > 0) s.bytesPerCell = static_cast<double>(s.tsfslBytes) / static_cast<double>(s.cells);
    if (s.tetEquivalent > 0)
        s.bytesPerTetEquivalent = static_cast<double>(s.tsfslBytes) / static_cast<double>(s.tetEquivalent);
    return s;
}

}  // namespace facetray::mesh::stats
