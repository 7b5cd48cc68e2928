#include "mesh/cell_builder.h"

#include <algorithm>
#include <array>

namespace facetray::mesh {

namespace {

// VTK's local faces (vtkTetra, vtkHexahedron, vtkWedge, vtkPyramid ::GetFaceArray); for a
// cell with VTK's positive point order each face's right-hand normal points outward.
struct FaceTable {
    uint32_t faceCount;
    std::array<std::array<int8_t, 4>, 6> faces;  // -1 pads triangles
};

constexpr FaceTable kTetraFaces{4, {{{0, 1, 3, -1}, {1, 2, 3, -1}, {2, 0, 3, -1}, {0, 2, 1, -1}}}};
constexpr FaceTable kHexahedronFaces{
    6, {{{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}}};
constexpr FaceTable kWedgeFaces{
    5, {{{0, 1, 2, -1}, {3, 5, 4, -1}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}}}};
constexpr FaceTable kPyramidFaces{
    5, {{{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}}}};

// A voxel orders its points along x, then y, then z; as a hexahedron they go round each layer.
constexpr std::array<uint32_t, 8> kVoxelToHexahedron{0, 1, 3, 2, 4, 5, 7, 6};

const FaceTable& faceTable(VtkCellType type) {
    switch (type) {
        case VtkCellType::Tetra: return kTetraFaces;
        case VtkCellType::Wedge: return kWedgeFaces;
        case VtkCellType::Pyramid: return kPyramidFaces;
        default: return kHexahedronFaces;
    }
}

uint64_t mix(uint64_t x) {
    // splitmix64 finaliser: cheap and spreads sequential point ids well.
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

std::string describeFace(const uint32_t* v, uint32_t n) {
    std::string s = "(";
    for (uint32_t k = 0; k < n; ++k) {
        if (k) s += ' ';
        s += std::to_string(v[k]);
    }
    return s + ')';
}

}  // namespace

std::optional<VtkCellType> vtkCellTypeFromCode(int code) {
    switch (code) {
        case 10: return VtkCellType::Tetra;
        case 11: return VtkCellType::Voxel;
        case 12: return VtkCellType::Hexahedron;
        case 13: return VtkCellType::Wedge;
        case 14: return VtkCellType::Pyramid;
        case 42: return VtkCellType::Polyhedron;
        default: return std::nullopt;
    }
}

std::string_view vtkCellTypeName(VtkCellType type) {
    switch (type) {
        case VtkCellType::Tetra: return "tetrahedron";
        case VtkCellType::Voxel: return "voxel";
        case VtkCellType::Hexahedron: return "hexahedron";
        case VtkCellType::Wedge: return "wedge";
        case VtkCellType::Pyramid: return "pyramid";
        case VtkCellType::Polyhedron: return "polyhedron";
    }
    return "unknown";
}

uint32_t vtkCellPointCount(VtkCellType type) {
    switch (type) {
        case VtkCellType::Tetra: return 4;
        case VtkCellType::Wedge: return 6;
        case VtkCellType::Pyramid: return 5;
        case VtkCellType::Voxel:
        case VtkCellType::Hexahedron: return 8;
        case VtkCellType::Polyhedron: return 0;
    }
    return 0;
}

CellBuilder::CellBuilder(std::string sourceName) : sourceName_(std::move(sourceName)) {}

void CellBuilder::reserve(uint32_t cells, size_t faceVertexEntries) {
    cellFaceBegin_.reserve(cells + 1);
    cellTypes_.reserve(cells);
    vertexBegin_.reserve(size_t(cells) * 6 + 1);
    vertices_.reserve(faceVertexEntries);
}

void CellBuilder::fail(const std::string& message) const {
    throw CellBuildError(sourceName_ + ": " + message);
}

void CellBuilder::addFace(const uint32_t* vertices, uint32_t count) {
    vertices_.insert(vertices_.end(), vertices, vertices + count);
    vertexBegin_.push_back(static_cast<uint32_t>(vertices_.size()));
}

void CellBuilder::closeCell(VtkCellType type) {
    cellFaceBegin_.push_back(static_cast<uint32_t>(vertexBegin_.size() - 1));
    cellTypes_.push_back(type);
}

void CellBuilder::addCell(VtkCellType type, std::span<const uint32_t> pointIds) {
    const uint32_t cell = cellCount();
    if (type == VtkCellType::Polyhedron)
        fail("cell " + std::to_string(cell) + " is a polyhedron, which needs its faces, not a point list");
    const uint32_t expected = vtkCellPointCount(type);
    if (pointIds.size() != expected)
        fail("cell " + std::to_string(cell) + ": a " + std::string(vtkCellTypeName(type)) + " needs " +
             std::to_string(expected) + " points, got " + std::to_string(pointIds.size()));
    std::array<uint32_t, 8> ids{};
    for (uint32_t k = 0; k < expected; ++k)
        ids[k] = type == VtkCellType::Voxel ? pointIds[kVoxelToHexahedron[k]] : pointIds[k];
    const FaceTable& table = faceTable(type);
    for (uint32_t f = 0; f < table.faceCount; ++f) {
        std::array<uint32_t, 4> face{};
        uint32_t n = 0;
        for (int8_t local : table.faces[f])
            if (local >= 0) face[n++] = ids[local];
        addFace(face.data(), n);
    }
    closeCell(type);
}

void CellBuilder::addPolyhedron(std::span<const std::vector<uint32_t>> faces) {
    const uint32_t cell = cellCount();
    if (faces.size() < 4)
        fail("cell " + std::to_string(cell) + ": a polyhedron needs at least 4 faces, got " +
             std::to_string(faces.size()));
    for (size_t k = 0; k < faces.size(); ++k) {
        if (faces[k].size() < 3)
            fail("cell " + std::to_string(cell) + ", face " + std::to_string(k) + ": a face needs at least 3 points, got " +
                 std::to_string(faces[k].size()));
        addFace(faces[k].data(), static_cast<uint32_t>(faces[k].size()));
    }
    closeCell(VtkCellType::Polyhedron);
}

void CellBuilder::addPolyhedron(std::span<const uint32_t> faceOffsets, std::span<const uint32_t> faceVertices) {
    const uint32_t cell = cellCount();
    const size_t faceCount = faceOffsets.empty() ? 0 : faceOffsets.size() - 1;
    if (faceCount < 4)
        fail("cell " + std::to_string(cell) + ": a polyhedron needs at least 4 faces, got " + std::to_string(faceCount));
    for (size_t k = 0; k < faceCount; ++k) {
        const uint32_t begin = faceOffsets[k], end = faceOffsets[k + 1];
        if (end < begin || end > faceVertices.size())
            fail("cell " + std::to_string(cell) + ", face " + std::to_string(k) + ": its vertex range is out of bounds");
        if (end - begin < 3)
            fail("cell " + std::to_string(cell) + ", face " + std::to_string(k) + ": a face needs at least 3 points, got " +
                 std::to_string(end - begin));
        addFace(faceVertices.data() + begin, end - begin);
    }
    closeCell(VtkCellType::Polyhedron);
}

void CellBuilder::reverseFace(uint32_t instance) {
    std::reverse(vertices_.begin() + vertexBegin_[instance], vertices_.begin() + vertexBegin_[instance + 1]);
}

// Orients a polyhedron's faces consistently with each other: across every edge the two
// faces must run in opposite directions. Also proves the surface closed and connected.
void CellBuilder::orientPolyhedronSurface(uint32_t cell) {
    struct Edge {
        uint32_t lo, hi, face;
        bool forward;  // the face runs lo -> hi
    };
    const uint32_t first = cellFaceBegin_[cell], faceCount = cellFaceBegin_[cell + 1] - first;
    std::vector<Edge> edges;
    for (uint32_t f = 0; f < faceCount; ++f) {
        const uint32_t b = vertexBegin_[first + f], n = vertexBegin_[first + f + 1] - b;
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t u = vertices_[b + k], v = vertices_[b + (k + 1) % n];
            edges.push_back({std::min(u, v), std::max(u, v), f, u < v});
        }
    }
    std::sort(edges.begin(), edges.end(),
              [](const Edge& a, const Edge& b) { return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi; });
    // Pair up each edge's two uses: partner[i] is the other use of edges[i].
    std::vector<uint32_t> partner(edges.size());
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
        if (j - i != 2)
            fail("cell " + std::to_string(cell) + " (polyhedron) is not closed: its edge (" + std::to_string(edges[i].lo) +
                 " " + std::to_string(edges[i].hi) + ") is used by " + std::to_string(j - i) +
                 " of its faces instead of 2");
        partner[i] = static_cast<uint32_t>(i + 1);
        partner[i + 1] = static_cast<uint32_t>(i);
        i = j;
    }
    std::vector<std::vector<uint32_t>> faceEdges(faceCount);
    for (uint32_t i = 0; i < edges.size(); ++i) faceEdges[edges[i].face].push_back(i);

    // Breadth-first over faces: flip[f] says whether face f must be reversed.
    std::vector<int8_t> flip(faceCount, -1);
    std::vector<uint32_t> queue{0};
    flip[0] = 0;
    for (size_t q = 0; q < queue.size(); ++q) {
        const uint32_t f = queue[q];
        for (uint32_t i : faceEdges[f]) {
            const Edge& other = edges[partner[i]];
            const int8_t wanted = static_cast<int8_t>(flip[f] ^ (edges[i].forward == other.forward));
            if (flip[other.face] < 0) {
                flip[other.face] = wanted;
                queue.push_back(other.face);
            } else if (flip[other.face] != wanted) {
                fail("cell " + std::to_string(cell) + " (polyhedron) cannot be oriented: its faces " + std::to_string(f) +
                     " and " + std::to_string(other.face) + " disagree across edge (" + std::to_string(edges[i].lo) + " " +
                     std::to_string(edges[i].hi) + ")");
            }
        }
    }
    if (queue.size() != faceCount)
        fail("cell " + std::to_string(cell) + " (polyhedron) is not one closed surface: only " +
             std::to_string(queue.size()) + " of its " + std::to_string(faceCount) + " faces are connected");
    for (uint32_t f = 0; f < faceCount; ++f)
        if (flip[f]) reverseFace(first + f);
}

// Makes the cell's (consistently oriented) faces point outward: the signed volume by the
// divergence theorem over fan triangles must be positive, otherwise every face is reversed.
void CellBuilder::orientCell(uint32_t cell, const std::vector<glm::dvec3>& points) {
    const uint32_t first = cellFaceBegin_[cell], last = cellFaceBegin_[cell + 1];
    for (uint32_t i = vertexBegin_[first]; i < vertexBegin_[last]; ++i)
        if (vertices_[i] >= points.size())
            fail("cell " + std::to_string(cell) + " refers to point " + std::to_string(vertices_[i]) + " but there are only " +
                 std::to_string(points.size()) + " points");
    if (cellTypes_[cell] == VtkCellType::Polyhedron) orientPolyhedronSurface(cell);

    const glm::dvec3 origin = points[vertices_[vertexBegin_[first]]];
    double sixVolume = 0.0;
    for (uint32_t f = first; f < last; ++f) {
        const uint32_t b = vertexBegin_[f], e = vertexBegin_[f + 1];
        const glm::dvec3 p0 = points[vertices_[b]] - origin;
        for (uint32_t k = b + 1; k + 1 < e; ++k)
            sixVolume += glm::dot(p0, glm::cross(points[vertices_[k]] - origin, points[vertices_[k + 1]] - origin));
    }
    if (sixVolume < 0.0)
        for (uint32_t f = first; f < last; ++f) reverseFace(f);
}

Mesh CellBuilder::finish(std::vector<glm::dvec3> points) {
    const uint32_t cells = cellCount();
    const uint32_t instances = static_cast<uint32_t>(vertexBegin_.size() - 1);
    for (uint32_t c = 0; c < cells; ++c) orientCell(c, points);

    std::vector<uint32_t> instanceCell(instances);
    for (uint32_t c = 0; c < cells; ++c)
        std::fill(instanceCell.begin() + cellFaceBegin_[c], instanceCell.begin() + cellFaceBegin_[c + 1], c);

    auto faceText = [&](uint32_t i) { return describeFace(vertices_.data() + vertexBegin_[i], vertexBegin_[i + 1] - vertexBegin_[i]); };
    std::vector<uint32_t> sortedA, sortedB;
    auto sortedSet = [&](uint32_t i, std::vector<uint32_t>& out) {
        out.assign(vertices_.begin() + vertexBegin_[i], vertices_.begin() + vertexBegin_[i + 1]);
        std::sort(out.begin(), out.end());
    };

    // Match faces by vertex set. Instances are bucketed by their smallest point id (a
    // counting sort, which keeps memory access local on ordered meshes), then sorted by a
    // hash of the sorted set inside each bucket; equal hashes are compared exactly.
    // mate[i] is the other instance of the same face, or -1 on the boundary.
    std::vector<uint64_t> setHash(instances);
    std::vector<uint32_t> bucketBegin(points.size() + 1, 0);
    for (uint32_t i = 0; i < instances; ++i) {
        sortedSet(i, sortedA);
        if (auto dup = std::adjacent_find(sortedA.begin(), sortedA.end()); dup != sortedA.end())
            fail("cell " + std::to_string(instanceCell[i]) + ", face " + std::to_string(i - cellFaceBegin_[instanceCell[i]]) +
                 " uses point " + std::to_string(*dup) + " twice");
        uint64_t h = mix(sortedA.size());
        for (uint32_t v : sortedA) h = mix(h ^ v);
        setHash[i] = h;
        ++bucketBegin[sortedA[0] + 1];
    }
    for (size_t p = 0; p < points.size(); ++p) bucketBegin[p + 1] += bucketBegin[p];
    std::vector<uint32_t> bucketed(instances);
    {
        std::vector<uint32_t> cursor(bucketBegin.begin(), bucketBegin.end() - 1);
        for (uint32_t i = 0; i < instances; ++i) {
            const uint32_t* v = vertices_.data() + vertexBegin_[i];
            bucketed[cursor[*std::min_element(v, v + (vertexBegin_[i + 1] - vertexBegin_[i]))]++] = i;
        }
    }
    std::vector<int32_t> mate(instances, -1);
    for (size_t p = 0; p < points.size(); ++p) {
        const auto b = bucketed.begin() + bucketBegin[p], e = bucketed.begin() + bucketBegin[p + 1];
        std::sort(b, e, [&](uint32_t x, uint32_t y) { return setHash[x] != setHash[y] ? setHash[x] < setHash[y] : x < y; });
        for (auto run = b; run != e;) {
            auto runEnd = run + 1;
            while (runEnd != e && setHash[*runEnd] == setHash[*run]) ++runEnd;
            for (auto a = run; a != runEnd; ++a) {
                if (mate[*a] != -1) continue;
                sortedSet(*a, sortedA);
                for (auto c = a + 1; c != runEnd; ++c) {
                    sortedSet(*c, sortedB);
                    if (sortedA != sortedB) continue;
                    if (mate[*a] != -1)
                        fail("face " + faceText(*a) + " is shared by more than two cells: cells " + std::to_string(instanceCell[*a]) +
                             ", " + std::to_string(instanceCell[mate[*a]]) + " and " + std::to_string(instanceCell[*c]));
                    if (instanceCell[*a] == instanceCell[*c])
                        fail("cell " + std::to_string(instanceCell[*a]) + " has face " + faceText(*a) + " twice");
                    mate[*a] = static_cast<int32_t>(*c);
                    mate[*c] = static_cast<int32_t>(*a);
                }
            }
            run = runEnd;
        }
    }
    setHash = {};
    bucketed = {};
    bucketBegin = {};

    Mesh mesh;
    mesh.sourceName = sourceName_;
    mesh.cellCount = cells;
    // Each face is stored by its first instance: size the arrays exactly.
    uint32_t faceCount = 0;
    size_t faceVertexCount = 0;
    for (uint32_t i = 0; i < instances; ++i)
        if (mate[i] < 0 || static_cast<uint32_t>(mate[i]) > i) {
            ++faceCount;
            faceVertexCount += vertexBegin_[i + 1] - vertexBegin_[i];
        }
    mesh.owner.reserve(faceCount);
    mesh.neighbour.reserve(faceCount);
    mesh.faceOffsets.reserve(faceCount + 1);
    mesh.faceVertices.reserve(faceVertexCount);
    for (uint32_t i = 0; i < instances; ++i) {
        const uint32_t* v = vertices_.data() + vertexBegin_[i];
        const uint32_t n = vertexBegin_[i + 1] - vertexBegin_[i];
        const int32_t other = mate[i];
        if (other >= 0 && static_cast<uint32_t>(other) < i) continue;  // stored with its owner
        if (other >= 0) {
            // The neighbour's outward order must be the owner's reversed (up to rotation).
            const uint32_t* w = vertices_.data() + vertexBegin_[other];
            const uint32_t start = static_cast<uint32_t>(std::find(w, w + n, v[0]) - w);
            bool reversed = true;
            for (uint32_t k = 0; k < n && reversed; ++k) reversed = w[(start + n - k) % n] == v[k];
            if (!reversed)
                fail("cells " + std::to_string(instanceCell[i]) + " and " + std::to_string(instanceCell[other]) +
                     " share face " + faceText(i) + " but do not lie on opposite sides of it (the neighbour lists it as " +
                     faceText(static_cast<uint32_t>(other)) + "): the cells overlap or the face is twisted");
        }
        mesh.addFace(v, n, static_cast<int32_t>(instanceCell[i]),
                     other >= 0 ? static_cast<int32_t>(instanceCell[other]) : kNoCell);
    }
    mesh.points = std::move(points);

    *this = CellBuilder(std::move(sourceName_));
    return mesh;
}

}  // namespace facetray::mesh
