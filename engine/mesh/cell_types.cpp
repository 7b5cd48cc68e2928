#include "mesh/cell_types.h"

#include <algorithm>
#include <vector>

namespace facetray::mesh {

std::string_view cellTypeName(CellType type) {
    switch (type) {
        case CellType::Tet: return "tet";
        case CellType::Pyramid: return "pyramid";
        case CellType::Prism: return "prism";
        case CellType::Hex: return "hex";
        case CellType::Polyhedron: return "polyhedron";
    }
    return "polyhedron";
}

CellType classifyCell(const Mesh& mesh, const CellFaces& cellFaces, uint32_t cell) {
    const uint32_t begin = cellFaces.offsets[cell], faceCount = cellFaces.count(cell);
    if (faceCount < 4 || faceCount > 6) return CellType::Polyhedron;

    uint32_t triangles = 0, quads = 0;
    std::vector<uint32_t> vertices;  // every face's vertices, with repeats
    for (uint32_t k = 0; k < faceCount; ++k) {
        const uint32_t f = cellFaces.faces[begin + k];
        const uint32_t n = mesh.faceSize(f);
        triangles += n == 3;
        quads += n == 4;
        vertices.insert(vertices.end(), mesh.faceBegin(f), mesh.faceBegin(f) + n);
    }
    std::sort(vertices.begin(), vertices.end());
    // Faces per vertex: a standard cell has 3 everywhere except a pyramid's apex (4).
    std::vector<uint32_t> degrees;
    for (size_t i = 0; i < vertices.size();) {
        size_t j = i;
        while (j < vertices.size() && vertices[j] == vertices[i]) ++j;
        degrees.push_back(uint32_t(j - i));
        i = j;
    }
    const size_t distinct = degrees.size();
    const auto degreeCount = [&](uint32_t d) { return size_t(std::count(degrees.begin(), degrees.end(), d)); };

    if (faceCount == 4 && triangles == 4 && distinct == 4 && degreeCount(3) == 4) return CellType::Tet;
    if (faceCount == 5 && triangles == 4 && quads == 1 && distinct == 5 && degreeCount(3) == 4 && degreeCount(4) == 1)
        return CellType::Pyramid;
    if (faceCount == 5 && triangles == 2 && quads == 3 && distinct == 6 && degreeCount(3) == 6) return CellType::Prism;
    if (faceCount == 6 && quads == 6 && distinct == 8 && degreeCount(3) == 8) return CellType::Hex;
    return CellType::Polyhedron;
}

std::array<uint64_t, kCellTypeCount> countCellTypes(const Mesh& mesh) {
    const CellFaces cellFaces = CellFaces::build(mesh);
    std::array<uint64_t, kCellTypeCount> counts{};
    for (uint32_t c = 0; c < mesh.cellCount; ++c) ++counts[size_t(classifyCell(mesh, cellFaces, c))];
    return counts;
}

uint32_t maxFacesPerCell(const Mesh& mesh) {
    std::vector<uint32_t> counts(mesh.cellCount, 0);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        ++counts[mesh.owner[f]];
        if (mesh.neighbour[f] != kNoCell) ++counts[mesh.neighbour[f]];
    }
    return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

uint32_t maxVerticesPerFace(const Mesh& mesh) {
    uint32_t result = 0;
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) result = std::max(result, mesh.faceSize(f));
    return result;
}

}  // namespace facetray::mesh
