#include "mesh/generators/generators.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/generators/box_grid.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh::generators {
namespace {

constexpr uint32_t kUnset = UINT32_MAX;
constexpr uint32_t kBoundaryCode = 0xFFFFFFF0u;  // + box side: the "neighbour" of a boundary face
constexpr uint32_t kFlipBit = 0x80000000u;
// How flat a patch of fine faces must be to become one polygon (|sum of area vectors| / sum
// of areas): 0.7 admits one right-angled fold (0.707), as warped as the least flat faces of
// the real dual mesh hotRoomDual (0.806) and a little more.
constexpr double kMinFlatness = 0.7;

// Which fine cells make up which polyhedron.
struct Agglomeration {
    std::vector<uint32_t> label;  // per fine cell
    uint32_t count = 0;
};

// The six face-neighbours of fine cell (i, j, k), or kUnset outside the grid.
std::array<uint32_t, 6> fineNeighbours(const BoxGrid& g, uint32_t c) {
    const uint32_t i = c % g.n[0], j = (c / g.n[0]) % g.n[1], k = c / (g.n[0] * g.n[1]);
    return {i > 0 ? c - 1 : kUnset,
            i + 1 < g.n[0] ? c + 1 : kUnset,
            j > 0 ? c - g.n[0] : kUnset,
            j + 1 < g.n[1] ? c + g.n[0] : kUnset,
            k > 0 ? c - g.n[0] * g.n[1] : kUnset,
            k + 1 < g.n[2] ? c + g.n[0] * g.n[1] : kUnset};
}

// Grows `target` regions from random seeds at once, by shortest paths over randomly
// weighted fine faces (integer weights 3..16, so a ring of buckets replaces a heap), so
// regions are connected, of similar size and irregular in shape.
Agglomeration grow(const BoxGrid& g, uint32_t target, uint64_t seed) {
    constexpr uint32_t kMinWeight = 3, kWeightSpan = 14, kBuckets = kMinWeight + kWeightSpan;
    const uint32_t n = uint32_t(g.cellCount());
    Agglomeration a;
    a.label.assign(n, kUnset);
    std::vector<uint32_t> best(n, UINT32_MAX);
    std::array<std::vector<std::pair<uint32_t, uint32_t>>, kBuckets> buckets;  // (cell, region) by distance mod kBuckets
    {
        // The first `target` entries of a partial Fisher-Yates shuffle are the seeds.
        std::vector<uint32_t> order(n);
        std::iota(order.begin(), order.end(), 0u);
        for (uint32_t s = 0; s < target; ++s) {
            const uint32_t pick = s + uint32_t(unitRandom(seed, s) * double(n - s));
            std::swap(order[s], order[std::min(pick, n - 1)]);
            best[order[s]] = 0;
            buckets[0].push_back({order[s], s});
        }
    }
    size_t pending = target;
    for (uint32_t distance = 0; pending; ++distance) {
        auto& bucket = buckets[distance % kBuckets];
        for (size_t b = 0; b < bucket.size(); ++b) {
            const auto [cell, region] = bucket[b];
            --pending;
            if (a.label[cell] != kUnset || best[cell] != distance) continue;
            a.label[cell] = region;
            const auto nbs = fineNeighbours(g, cell);
            for (uint32_t d = 0; d < 6; ++d) {
                const uint32_t nb = nbs[d];
                if (nb == kUnset || a.label[nb] != kUnset) continue;
                const uint64_t faceKey = uint64_t(std::min(cell, nb)) * 3 + d / 2;
                const uint32_t next = distance + kMinWeight + uint32_t(kWeightSpan * unitRandom(seed ^ 0xA5A5A5A5ull, faceKey));
                if (next < best[nb]) {
                    best[nb] = next;
                    buckets[next % kBuckets].push_back({nb, region});
                    ++pending;
                }
            }
        }
        bucket.clear();
    }
    a.count = target;
    return a;
}

// Two fine cells of one region that touch only along an edge (the other two cells around
// that edge belong elsewhere) would make the region's surface use the edge four times.
// One of the four cells changes region so that two face-neighbours share one; the change
// always lowers a cell's label, so the passes end.
void removeEdgeContacts(const BoxGrid& g, Agglomeration& a) {
    uint32_t* label = a.label.data();
    // q0..q3 around the edge in cyclic order; q0 and q2 share a label, q1 and q3 differ from it.
    auto resolve = [label](uint32_t q0, uint32_t q1, uint32_t q3) {
        const uint32_t same = label[q0];
        if (label[q1] == same || label[q3] == same) return false;
        const uint32_t other = std::min(label[q1], label[q3]);
        if (other < same) {
            label[q0] = other;  // q0 joins its face-neighbour with the lower label
        } else {
            uint32_t& higher = label[q1] > label[q3] ? label[q1] : label[q3];
            higher = same;
        }
        return true;
    };
    for (bool changed = true; changed;) {
        changed = false;
        for (int axis = 0; axis < 3; ++axis) {
            const int b = (axis + 1) % 3, c = (axis + 2) % 3;
            uint32_t idx[3];
            for (uint32_t pc = 1; pc < g.n[c]; ++pc)
                for (uint32_t pb = 1; pb < g.n[b]; ++pb)
                    for (uint32_t t = 0; t < g.n[axis]; ++t) {
                        uint32_t q[4];
                        const uint32_t ob[4] = {pb - 1, pb, pb, pb - 1}, oc[4] = {pc - 1, pc - 1, pc, pc};
                        for (int r = 0; r < 4; ++r) {
                            idx[axis] = t;
                            idx[b] = ob[r];
                            idx[c] = oc[r];
                            q[r] = g.cell(idx[0], idx[1], idx[2]);
                        }
                        if (label[q[0]] == label[q[2]]) changed |= resolve(q[0], q[1], q[3]);
                        else if (label[q[1]] == label[q[3]]) changed |= resolve(q[1], q[2], q[0]);
                    }
        }
    }
}

// Renumbers regions by face-connected component, so every polyhedron is one piece and
// regions that lost all their cells disappear.
void splitComponents(const BoxGrid& g, Agglomeration& a) {
    const uint32_t n = uint32_t(g.cellCount());
    std::vector<uint32_t> component(n, kUnset), stack;
    uint32_t count = 0;
    for (uint32_t start = 0; start < n; ++start) {
        if (component[start] != kUnset) continue;
        component[start] = count;
        stack.push_back(start);
        while (!stack.empty()) {
            const uint32_t c = stack.back();
            stack.pop_back();
            for (uint32_t nb : fineNeighbours(g, c))
                if (nb != kUnset && component[nb] == kUnset && a.label[nb] == a.label[c]) {
                    component[nb] = count;
                    stack.push_back(nb);
                }
        }
        ++count;
    }
    a.label = std::move(component);
    a.count = count;
}

// Calls fn(begin, end) for each run of consecutive equal elements of a sorted vector.
template <typename T, typename Same, typename Fn>
void forEachRun(const std::vector<T>& items, Same&& same, Fn&& fn) {
    size_t begin = 0;
    for (size_t i = 1; i <= items.size(); ++i)
        if (i == items.size() || !same(items[begin], items[i])) {
            fn(begin, i);
            begin = i;
        }
}

// One fine face between two regions (or a region and a box side); 12 bytes, as there are
// about 20 per polyhedron.
struct Interface {
    uint32_t owner;
    uint32_t other;     // neighbour region, or kBoundaryCode + box side
    uint32_t fineFace;  // index into the grid's faces; kFlipBit: normal against +axis
    bool operator<(const Interface& o) const { return std::tie(owner, other, fineFace) < std::tie(o.owner, o.other, o.fineFace); }
};

class FineFaces {
public:
    explicit FineFaces(const BoxGrid& g) : g_(g) {
        uint32_t begin = 0;
        for (int axis = 0; axis < 3; ++axis) {
            m_[axis] = {g.n[0], g.n[1], g.n[2]};
            ++m_[axis][axis];
            begin_[axis] = begin;
            begin += m_[axis][0] * m_[axis][1] * m_[axis][2];
        }
    }
    uint32_t index(int axis, uint32_t i, uint32_t j, uint32_t k) const { return begin_[axis] + i + m_[axis][0] * (j + m_[axis][1] * k); }
    // The face's quad as seen from its owner: flipped when the owner lies above it.
    std::array<uint32_t, 4> quad(uint32_t code) const {
        uint32_t f = code & ~kFlipBit;
        const int axis = f >= begin_[2] ? 2 : f >= begin_[1] ? 1 : 0;
        f -= begin_[axis];
        const uint32_t i = f % m_[axis][0], j = (f / m_[axis][0]) % m_[axis][1], k = f / (m_[axis][0] * m_[axis][1]);
        auto v = g_.faceVertices(axis, i, j, k);
        if (code & kFlipBit) std::swap(v[1], v[3]);
        return v;
    }

private:
    const BoxGrid& g_;
    std::array<std::array<uint32_t, 3>, 3> m_;
    uint32_t begin_[3];
};

std::vector<Interface> collectInterfaces(const BoxGrid& g, const FineFaces& faces, const Agglomeration& a) {
    // Two passes, counting and then filling, so the list is allocated once at its size.
    std::vector<Interface> result;
    size_t count = 0;
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) result.reserve(count);
        g.forEachFace([&](int axis, uint32_t i, uint32_t j, uint32_t k) {
            const auto cells = g.faceCells(axis, i, j, k);
            const bool boundary = cells[0] == kNoCell || cells[1] == kNoCell;
            if (!boundary && a.label[cells[0]] == a.label[cells[1]]) return;
            if (pass == 0) {
                ++count;
                return;
            }
            const uint32_t code = faces.index(axis, i, j, k);
            if (boundary) {
                const bool high = cells[1] == kNoCell;  // on the +axis side of the box
                result.push_back({a.label[high ? cells[0] : cells[1]], kBoundaryCode + 2 * axis + high, high ? code : code | kFlipBit});
                return;
            }
            const uint32_t lo = a.label[cells[0]], hi = a.label[cells[1]];
            result.push_back({std::min(lo, hi), std::max(lo, hi), lo < hi ? code : code | kFlipBit});
        });
    }
    std::sort(result.begin(), result.end());
    return result;
}

// Merges the fine faces between one pair of regions into polygons where they form a disk
// that is flat enough.
class PatchMerger {
public:
    PatchMerger(const std::vector<glm::dvec3>& points, uint32_t maxVertices) : points_(points), maxVertices_(maxVertices) {}

    // Calls emit(vertices, count) for each output face of the group. Patches grow greedily
    // from each quad not yet used, over shared edges, for as long as they stay mergeable.
    template <typename Emit>
    void merge(const std::vector<std::array<uint32_t, 4>>& quads, Emit&& emit) {
        const uint32_t n = uint32_t(quads.size());
        if (n == 1) {
            emit(quads[0].data(), 4u);
            return;
        }
        edges_.clear();
        for (uint32_t f = 0; f < n; ++f)
            for (int e = 0; e < 4; ++e) {
                const uint32_t a = quads[f][e], b = quads[f][(e + 1) % 4];
                edges_.push_back({std::min(a, b), std::max(a, b), a, f});
            }
        std::sort(edges_.begin(), edges_.end(), [](const Edge& x, const Edge& y) { return std::tie(x.lo, x.hi, x.face) < std::tie(y.lo, y.hi, y.face); });
        adjacency_.assign(n, {});
        forEachRun(edges_, sameEdge, [&](size_t begin, size_t end) {
            if (end - begin != 2) return;  // only faces that meet along a manifold edge merge
            adjacency_[edges_[begin].face].push_back(edges_[begin + 1].face);
            adjacency_[edges_[begin + 1].face].push_back(edges_[begin].face);
        });
        used_.assign(n, false);
        for (uint32_t seed = 0; seed < n; ++seed) {
            if (used_[seed]) continue;
            used_[seed] = true;
            members_.assign(1, seed);
            for (bool grew = true; grew;) {
                grew = false;
                for (size_t m = 0; m < members_.size(); ++m)
                    for (uint32_t candidate : adjacency_[members_[m]]) {
                        if (used_[candidate]) continue;
                        members_.push_back(candidate);
                        if (mergeComponent(quads, members_)) {
                            used_[candidate] = true;
                            grew = true;
                        } else {
                            members_.pop_back();
                        }
                    }
            }
            if (members_.size() == 1) {
                emit(quads[seed].data(), 4u);
            } else {
                mergeComponent(quads, members_);
                emit(loop_.data(), uint32_t(loop_.size()));
            }
        }
    }

private:
    struct Edge {
        uint32_t lo, hi, from, face;
    };
    static bool sameEdge(const Edge& a, const Edge& b) { return a.lo == b.lo && a.hi == b.hi; }

    // Builds loop_ from the component's boundary; false unless it is one simple loop around
    // a disk whose fan around its centroid faces one way.
    bool mergeComponent(const std::vector<std::array<uint32_t, 4>>& quads, const std::vector<uint32_t>& members) {
        componentEdges_.clear();
        vertices_.clear();
        for (uint32_t f : members)
            for (int e = 0; e < 4; ++e) {
                const uint32_t a = quads[f][e], b = quads[f][(e + 1) % 4];
                componentEdges_.push_back({std::min(a, b), std::max(a, b), a, f});
                vertices_.push_back(a);
            }
        std::sort(vertices_.begin(), vertices_.end());
        const size_t vertexCount = size_t(std::unique(vertices_.begin(), vertices_.end()) - vertices_.begin());
        std::sort(componentEdges_.begin(), componentEdges_.end(), [](const Edge& x, const Edge& y) { return std::tie(x.lo, x.hi) < std::tie(y.lo, y.hi); });
        boundary_.clear();
        size_t edgeCount = 0;
        bool manifold = true;
        forEachRun(componentEdges_, sameEdge, [&](size_t begin, size_t end) {
            ++edgeCount;
            if (end - begin > 2 || (end - begin == 2 && componentEdges_[begin].from == componentEdges_[begin + 1].from)) manifold = false;
            if (end - begin == 1) {
                const Edge& e = componentEdges_[begin];
                boundary_.push_back({e.from, e.from == e.lo ? e.hi : e.lo});
            }
        });
        // Euler characteristic 1 and one boundary loop: a disk.
        if (!manifold) return false;
        if (int64_t(vertexCount) - int64_t(edgeCount) + int64_t(members.size()) != 1) return false;
        if (boundary_.size() < 3 || boundary_.size() > maxVertices_) return false;
        std::sort(boundary_.begin(), boundary_.end());
        for (size_t i = 1; i < boundary_.size(); ++i)
            if (boundary_[i].first == boundary_[i - 1].first) return false;  // a vertex the loop passes twice
        loop_.clear();
        uint32_t v = boundary_.front().first;
        for (size_t step = 0; step < boundary_.size(); ++step) {
            loop_.push_back(v);
            auto next = std::lower_bound(boundary_.begin(), boundary_.end(), std::pair<uint32_t, uint32_t>(v, 0));
            if (next == boundary_.end() || next->first != v) return false;
            v = next->second;
            if (v == loop_.front() && step + 1 < boundary_.size()) return false;  // several loops
        }
        if (v != loop_.front()) return false;
        return fanFacesOneWay(quads, members);
    }

    // The fine faces must be nearly flat together (|sum of area vectors| / sum of areas at
    // least kMinFlatness; a folded patch would become a polygon cutting through its cell), and
    // every triangle of the polygon's fan around its centroid must face along its normal, so
    // the fan is a proper surface and not folded over itself.
    bool fanFacesOneWay(const std::vector<std::array<uint32_t, 4>>& quads, const std::vector<uint32_t>& members) const {
        glm::dvec3 patchNormal(0.0);
        double patchArea = 0.0;
        for (uint32_t f : members) {
            const auto& q = quads[f];
            const glm::dvec3 n = 0.5 * glm::cross(points_[q[2]] - points_[q[0]], points_[q[3]] - points_[q[1]]);
            patchNormal += n;
            patchArea += glm::length(n);
        }
        if (glm::length(patchNormal) < kMinFlatness * patchArea) return false;
        const size_t n = loop_.size();
        glm::dvec3 average(0.0);
        for (uint32_t v : loop_) average += points_[v];
        average /= double(n);
        glm::dvec3 normal(0.0), weighted(0.0);
        double area = 0.0;
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 &a = points_[loop_[i]], &b = points_[loop_[(i + 1) % n]];
            const glm::dvec3 t = glm::cross(b - a, average - a);
            normal += t;
            area += glm::length(t);
            weighted += glm::length(t) * (a + b + average);
        }
        const glm::dvec3 centroid = weighted / (3.0 * area);
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 &a = points_[loop_[i]], &b = points_[loop_[(i + 1) % n]];
            if (glm::dot(glm::cross(a - centroid, b - centroid), normal) <= 0.0) return false;
        }
        return true;
    }

    const std::vector<glm::dvec3>& points_;
    uint32_t maxVertices_;
    std::vector<uint32_t> members_, vertices_, loop_;
    std::vector<std::vector<uint32_t>> adjacency_;
    std::vector<bool> used_;
    std::vector<Edge> edges_, componentEdges_;
    std::vector<std::pair<uint32_t, uint32_t>> boundary_;  // directed boundary edges (from, to)
};

}  // namespace

Mesh generatePoly(GeneratorSpec& spec) {
    const int64_t target = spec.integer("cells", 20000, 1, 20'000'000);
    const int64_t finePerCell = spec.integer("fine", 8, 2, 64);
    const uint32_t maxFaceVertices = uint32_t(spec.integer("max_face_vertices", 32, 4, 60));
    BoxGrid grid;
    grid.perturbation = spec.real("perturbation", 0.25, 0.0, 0.4);
    grid.seed = uint64_t(spec.integer("seed", 1, 0, INT64_MAX));
    grid.size = {spec.real("sx", 1.0, 1e-9, 1e9), spec.real("sy", 1.0, 1e-9, 1e9), spec.real("sz", 1.0, 1e-9, 1e9)};
    spec.rejectUnknownKeys();
    const double spacing = std::cbrt(grid.size.x * grid.size.y * grid.size.z / double(target * finePerCell));
    for (int a = 0; a < 3; ++a) grid.n[a] = uint32_t(std::max(1.0, std::round(grid.size[a] / spacing)));
    if (grid.pointCount() * 3 >= kFlipBit) throw MeshError(spec.text() + ": the fine grid would be too large.");
    const uint32_t regions = uint32_t(std::min<uint64_t>(uint64_t(target), grid.cellCount()));

    Agglomeration agglomeration = grow(grid, regions, grid.seed);
    removeEdgeContacts(grid, agglomeration);
    splitComponents(grid, agglomeration);

    const FineFaces fineFaces(grid);
    std::vector<Interface> interfaces = collectInterfaces(grid, fineFaces, agglomeration);
    std::vector<glm::dvec3> finePoints = grid.points();

    Mesh mesh;
    mesh.sourceName = spec.text();
    mesh.cellCount = agglomeration.count;
    agglomeration.label = {};
    std::vector<Mesh> sides(6);  // boundary faces by box side, appended after the internal faces
    PatchMerger merger(finePoints, maxFaceVertices);
    std::vector<std::array<uint32_t, 4>> quads;
    auto sameKey = [](const Interface& a, const Interface& b) { return a.owner == b.owner && a.other == b.other; };
    forEachRun(interfaces, sameKey, [&](size_t begin, size_t end) {
        quads.clear();
        for (size_t k = begin; k < end; ++k) quads.push_back(fineFaces.quad(interfaces[k].fineFace));
        const int32_t owner = int32_t(interfaces[begin].owner);
        const uint32_t other = interfaces[begin].other;
        Mesh& destination = other >= kBoundaryCode ? sides[other - kBoundaryCode] : mesh;
        const int32_t neighbour = other >= kBoundaryCode ? kNoCell : int32_t(other);
        merger.merge(quads, [&](const uint32_t* v, uint32_t count) { destination.addFace(v, count, owner, neighbour); });
    });
    interfaces = {};
    for (int side = 0; side < 6; ++side) {
        mesh.patches.push_back({kBoxPatchNames[side], "patch", mesh.faceCount(), sides[side].faceCount()});
        for (uint32_t f = 0; f < sides[side].faceCount(); ++f)
            mesh.addFace(sides[side].faceBegin(f), sides[side].faceSize(f), sides[side].owner[f], kNoCell);
        sides[side] = Mesh();
    }

    // Points inside merged faces are used by no face any more: keep only used ones.
    std::vector<uint32_t> remap(finePoints.size(), kUnset);
    for (uint32_t v : mesh.faceVertices) remap[v] = 0;
    uint32_t used = 0;
    for (uint32_t& r : remap)
        if (r != kUnset) r = used++;
    for (size_t p = 0; p < finePoints.size(); ++p)  // in place: remap[p] <= p
        if (remap[p] != kUnset) finePoints[remap[p]] = finePoints[p];
    finePoints.resize(used);
    mesh.points = std::move(finePoints);
    for (uint32_t& v : mesh.faceVertices) v = remap[v];
    return mesh;
}

}  // namespace facetray::mesh::generators
