#include "mesh/validate.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mesh/geometry.h"
#include "mesh/mesh_error.h"
#include "mesh/parallel_for.h"

namespace facetray::mesh {
namespace {

class ProblemList {
public:
    ProblemList(const Mesh& mesh, size_t limit) : source_(mesh.sourceName.empty() ? "mesh" : mesh.sourceName), limit_(limit) {}
    bool full() const { return problems_.size() >= limit_; }
    void add(const std::string& what) {
        if (!full()) problems_.push_back(source_ + ": " + what);
    }
    std::vector<std::string> take() { return std::move(problems_); }
    size_t size() const { return problems_.size(); }
    size_t remaining() const { return limit_ - problems_.size(); }
    // Appends problems found elsewhere (already prefixed with the source) up to the limit.
    void append(std::vector<std::string> more) {
        for (std::string& p : more)
            if (!full()) problems_.push_back(std::move(p));
    }

private:
    std::string source_;
    size_t limit_;
    std::vector<std::string> problems_;
};

std::string str(const glm::dvec3& p) {
    std::ostringstream s;
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

// Array sizes agree; without this nothing else can be indexed safely.
bool checkArrays(const Mesh& mesh, ProblemList& problems) {
    if (mesh.neighbour.size() != mesh.owner.size()) {
        problems.add("there are " + std::to_string(mesh.owner.size()) + " owner entries but " +
                     std::to_string(mesh.neighbour.size()) + " neighbour entries.");
        return false;
    }
    if (mesh.faceOffsets.size() != mesh.owner.size() + 1) {
        problems.add("there are " + std::to_string(mesh.owner.size()) + " faces but " +
                     std::to_string(mesh.faceOffsets.size()) + " face offsets (expected one more than faces).");
        return false;
    }
    if (mesh.faceOffsets.front() != 0 || mesh.faceOffsets.back() != mesh.faceVertices.size()) {
        problems.add("the face offsets do not span the face vertex list.");
        return false;
    }
    for (uint32_t f = 0; f < mesh.faceCount(); ++f)
        if (mesh.faceOffsets[f + 1] < mesh.faceOffsets[f]) {
            problems.add("face " + std::to_string(f) + " has a decreasing offset.");
            return false;
        }
    if (mesh.cellCount == 0 || mesh.faceCount() == 0 || mesh.points.empty()) {
        problems.add("the mesh is empty (" + std::to_string(mesh.cellCount) + " cells, " +
                     std::to_string(mesh.faceCount()) + " faces, " + std::to_string(mesh.points.size()) + " points).");
        return false;
    }
    return true;
}

void checkPoints(const Mesh& mesh, ProblemList& problems) {
    for (size_t p = 0; p < mesh.points.size() && !problems.full(); ++p) {
        const glm::dvec3& x = mesh.points[p];
        if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
            problems.add("point " + std::to_string(p) + " has a non-finite coordinate " + str(x) + ".");
    }
}

// Returns whether every face can be indexed (vertex and cell ids in range).
bool checkFaces(const Mesh& mesh, ProblemList& problems) {
    const size_t before = problems.size();
    std::vector<uint32_t> sorted;
    for (uint32_t f = 0; f < mesh.faceCount() && !problems.full(); ++f) {
        const auto face = [f] { return "face " + std::to_string(f); };
        const uint32_t n = mesh.faceSize(f);
        if (n < 3) problems.add(face() + " has " + std::to_string(n) + " vertices (a face needs at least 3).");
        const uint32_t* v = mesh.faceBegin(f);
        bool inRange = true;
        for (uint32_t i = 0; i < n; ++i)
            if (v[i] >= mesh.points.size()) {
                problems.add(face() + " uses vertex " + std::to_string(v[i]) + " but there are only " +
                             std::to_string(mesh.points.size()) + " points.");
                inRange = false;
                break;
            }
        sorted.assign(v, v + n);
        std::sort(sorted.begin(), sorted.end());
        if (inRange) {
            auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
            if (repeated != sorted.end())
                problems.add(face() + " uses vertex " + std::to_string(*repeated) + " more than once.");
        }
        const int32_t o = mesh.owner[f], nb = mesh.neighbour[f];
        if (o < 0 || uint32_t(o) >= mesh.cellCount)
            problems.add(face() + " has owner cell " + std::to_string(o) + " outside 0.." + std::to_string(mesh.cellCount - 1) + ".");
        if (nb != kNoCell && (nb < 0 || uint32_t(nb) >= mesh.cellCount))
            problems.add(face() + " has neighbour cell " + std::to_string(nb) + " outside 0.." + std::to_string(mesh.cellCount - 1) + ".");
        if (nb == o) problems.add(face() + " has cell " + std::to_string(o) + " as both owner and neighbour.");
    }
    return problems.size() == before;
}

// The first face of `cell` with the edge lo-hi, for messages.
uint32_t faceWithEdge(const Mesh& mesh, const CellFaces& cellFaces, uint32_t cell, uint32_t lo, uint32_t hi) {
    for (uint32_t k = cellFaces.offsets[cell]; k < cellFaces.offsets[cell + 1]; ++k) {
        const uint32_t f = cellFaces.faces[k], n = mesh.faceSize(f);
        const uint32_t* v = mesh.faceBegin(f);
        for (uint32_t i = 0; i < n; ++i)
            if (std::min(v[i], v[(i + 1) % n]) == lo && std::max(v[i], v[(i + 1) % n]) == hi) return f;
    }
    return UINT32_MAX;
}

// An edge of a cell's outward surface: (lo << 33) | (hi << 1) | (1 if it runs lo -> hi).
// Sorting these puts each edge's uses side by side.
uint64_t directedEdge(uint32_t from, uint32_t to) {
    const uint64_t lo = std::min(from, to), hi = std::max(from, to);
    return lo << 33 | hi << 1 | uint64_t(from < to);
}

// Closedness of cells begin .. end.
void checkCellRange(const Mesh& mesh, const CellFaces& cellFaces, size_t begin, size_t end, ProblemList& problems) {
    std::vector<uint64_t> edges;
    for (size_t c = begin; c < end && !problems.full(); ++c) {
        if (cellFaces.count(uint32_t(c)) == 0) {
            problems.add("cell " + std::to_string(c) + " has no faces.");
            continue;
        }
        edges.clear();
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1]; ++k) {
            const uint32_t f = cellFaces.faces[k];
            const bool outward = mesh.owner[f] == int32_t(c);
            const uint32_t* v = mesh.faceBegin(f);
            const uint32_t n = mesh.faceSize(f);
            for (uint32_t i = 0; i < n; ++i) {
                const uint32_t a = v[i], b = v[i + 1 < n ? i + 1 : 0];
                edges.push_back(outward ? directedEdge(a, b) : directedEdge(b, a));
            }
        }
        std::sort(edges.begin(), edges.end());
        // A closed, consistently oriented cell uses every edge exactly once each way: the
        // sorted list is pairs (backward, forward) of one edge.
        for (size_t i = 0; i < edges.size();) {
            const uint64_t edge = edges[i] >> 1;
            size_t j = i, forward = 0;
            for (; j < edges.size() && edges[j] >> 1 == edge; ++j) forward += edges[j] & 1;
            const size_t backward = (j - i) - forward;
            if (forward != 1 || backward != 1) {
                const uint32_t lo = uint32_t(edge >> 32), hi = uint32_t(edge & 0xFFFFFFFFu);
                problems.add("cell " + std::to_string(c) + " is not closed: its edge " + std::to_string(lo) + "-" +
                             std::to_string(hi) + " (face " + std::to_string(faceWithEdge(mesh, cellFaces, uint32_t(c), lo, hi)) +
                             ") is used " + std::to_string(forward) + " time(s) in one direction and " + std::to_string(backward) +
                             " in the other (a closed, consistently oriented cell uses it once each way).");
                break;
            }
            i = j;
        }
    }
}

void checkCells(const Mesh& mesh, ProblemList& problems) {
    const CellFaces cellFaces = CellFaces::build(mesh);
    // Each range keeps its own first problems; in range order they are the mesh's first ones.
    std::vector<ProblemList> found(parallelRanges(mesh.cellCount), ProblemList(mesh, problems.remaining()));
    parallelFor(mesh.cellCount, [&](size_t begin, size_t end, size_t range) { checkCellRange(mesh, cellFaces, begin, end, found[range]); });
    for (ProblemList& list : found) problems.append(list.take());
    if (problems.size()) return;
    const std::vector<double> volumes = cellVolumes(mesh);
    for (uint32_t c = 0; c < mesh.cellCount && !problems.full(); ++c)
        if (!(volumes[c] > 0.0))
            problems.add("cell " + std::to_string(c) + " has volume " + std::to_string(volumes[c]) +
                         ": its faces point into it (owner faces must point out, neighbour faces in).");
}

}  // namespace

std::vector<std::string> findMeshProblems(const Mesh& mesh, size_t maxProblems) {
    ProblemList problems(mesh, std::max<size_t>(maxProblems, 1));
    if (!checkArrays(mesh, problems)) return problems.take();
    checkPoints(mesh, problems);
    if (checkFaces(mesh, problems) && !problems.full()) checkCells(mesh, problems);
    return problems.take();
}

void validateMesh(const Mesh& mesh) {
    const std::vector<std::string> problems = findMeshProblems(mesh, 20);
    if (problems.empty()) return;
    std::string message = problems.front();
    if (problems.size() > 1)
        message += " (" + std::to_string(problems.size() - 1) + (problems.size() == 20 ? " or more" : "") + " further problems)";
    throw MeshError(message);
}

void validateFieldData(const Mesh& mesh, const FieldData& data) {
    const bool cells = data.info.location == FieldLocation::Cell;
    const size_t tuples = cells ? mesh.cellCount : mesh.points.size();
    const std::string what = (mesh.sourceName.empty() ? std::string("mesh") : mesh.sourceName) + ": field '" +
                             data.info.name + "' at time " + data.time;
    const size_t expected = tuples * size_t(data.info.components);
    if (data.values.size() != expected)
        throw MeshError(what + " has " + std::to_string(data.values.size()) + " values but the mesh needs " +
                        std::to_string(expected) + " (" + std::to_string(data.info.components) + " per " +
                        (cells ? "cell" : "point") + ").");
    for (size_t i = 0; i < data.values.size(); ++i)
        if (!std::isfinite(data.values[i]))
            throw MeshError(what + " has the non-finite value " + std::to_string(data.values[i]) + " at " +
                            (cells ? "cell " : "point ") + std::to_string(i / data.info.components) + ".");
}

}  // namespace facetray::mesh
