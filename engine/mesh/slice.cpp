#include "mesh/slice.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "mesh/geometry.h"
#include "mesh/parallel_for.h"
#include "mesh/tsfsl/layout.h"

namespace facetray::mesh {

namespace {

// A node of a face triangulation: a mesh point, or (from pointCount on) a face's fan centroid.
using Node = uint64_t;

// A point where the plane crosses the edge between two nodes, named by the pair so that
// the two cells sharing the edge meet at the same point.
struct EdgeKey {
    Node lo, hi;
    bool operator==(const EdgeKey&) const = default;
};

struct Segment {
    EdgeKey a, b;
};

struct SectionPoints {
    std::vector<glm::dvec3> world;
    std::vector<double> values;
    std::vector<glm::dvec2> planar;
};

double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool insideTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

double signedArea(const std::vector<glm::dvec2>& p, const std::vector<uint32_t>& ring) {
    double area = 0.0;
    for (size_t i = 0; i < ring.size(); ++i) {
        const glm::dvec2& a = p[ring[i]];
        const glm::dvec2& b = p[ring[(i + 1) % ring.size()]];
        area += a.x * b.y - a.y * b.x;
    }
    return 0.5 * area;
}

bool insideRing(const glm::dvec2& q, const std::vector<glm::dvec2>& p, const std::vector<uint32_t>& ring) {
    bool inside = false;
    for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const glm::dvec2& a = p[ring[i]];
        const glm::dvec2& b = p[ring[j]];
        if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
}

bool crossesProperly(const glm::dvec2& p1, const glm::dvec2& p2, const glm::dvec2& q1, const glm::dvec2& q2) {
    if (p1 == q1 || p1 == q2 || p2 == q1 || p2 == q2) return false;
    const double a = cross(p1, p2, q1), b = cross(p1, p2, q2), c = cross(q1, q2, p1), d = cross(q1, q2, p2);
    return ((a > 0.0 && b < 0.0) || (a < 0.0 && b > 0.0)) && ((c > 0.0 && d < 0.0) || (c < 0.0 && d > 0.0));
}

// Splices `hole` (clockwise) into `outer` (counter-clockwise) along the shortest bridge from
// the hole's rightmost point to an outer point that crosses none of the `blockers`' edges.
void bridgeHole(const std::vector<glm::dvec2>& p, std::vector<uint32_t>& outer, const std::vector<uint32_t>& hole,
                const std::vector<const std::vector<uint32_t>*>& blockers) {
    const size_t m = size_t(std::max_element(hole.begin(), hole.end(), [&](uint32_t a, uint32_t b) {
                                return p[a].x < p[b].x;
                            }) - hole.begin());
    const glm::dvec2 from = p[hole[m]];
    std::vector<size_t> candidates(outer.size());
    for (size_t i = 0; i < candidates.size(); ++i) candidates[i] = i;
    std::sort(candidates.begin(), candidates.end(), [&](size_t a, size_t b) {
        return glm::length(p[outer[a]] - from) < glm::length(p[outer[b]] - from);
    });
    auto visible = [&](size_t k) {
        for (const std::vector<uint32_t>* ring : blockers)
            for (size_t i = 0; i < ring->size(); ++i)
                if (crossesProperly(from, p[outer[k]], p[(*ring)[i]], p[(*ring)[(i + 1) % ring->size()]])) return false;
        return true;
    };
    const auto chosen = std::find_if(candidates.begin(), candidates.end(), visible);
    const size_t k = chosen == candidates.end() ? candidates.front() : *chosen;
    std::vector<uint32_t> spliced(outer.begin(), outer.begin() + long(k) + 1);
    for (size_t i = 0; i <= hole.size(); ++i) spliced.push_back(hole[(m + i) % hole.size()]);
    spliced.insert(spliced.end(), outer.begin() + long(k), outer.end());
    outer = std::move(spliced);
}

// Counter-clockwise rings are outer boundaries; each clockwise one (a hole: another cell
// passes through this one) is bridged into the smallest outer ring around it.
std::vector<std::vector<uint32_t>> withHolesBridged(const std::vector<glm::dvec2>& p,
                                                    const std::vector<std::vector<uint32_t>>& rings) {
    std::vector<std::vector<uint32_t>> outers, holes;
    std::vector<double> outerAreas;
    for (const std::vector<uint32_t>& ring : rings) {
        const double area = signedArea(p, ring);
        if (area >= 0.0) {
            outers.push_back(ring);
            outerAreas.push_back(area);
        } else {
            holes.push_back(ring);
        }
    }
    std::vector<std::vector<const std::vector<uint32_t>*>> holesOf(outers.size());
    for (const std::vector<uint32_t>& hole : holes) {
        size_t best = outers.size();
        for (size_t o = 0; o < outers.size(); ++o)
            if (insideRing(p[hole.front()], p, outers[o]) && (best == outers.size() || outerAreas[o] < outerAreas[best]))
                best = o;
        if (best == outers.size()) continue;  // a clockwise ring around nothing: a broken cell
        holesOf[best].push_back(&hole);
    }
    for (size_t o = 0; o < outers.size(); ++o) {
        std::vector<const std::vector<uint32_t>*>& inner = holesOf[o];
        std::sort(inner.begin(), inner.end(), [&](const auto* a, const auto* b) {
            auto right = [&](const std::vector<uint32_t>* r) {
                double x = -1e300;
                for (uint32_t i : *r) x = std::max(x, p[i].x);
                return x;
            };
            return right(a) > right(b);
        });
        for (size_t h = 0; h < inner.size(); ++h) {
            std::vector<const std::vector<uint32_t>*> blockers{&outers[o]};
            blockers.insert(blockers.end(), inner.begin(), inner.end());
            bridgeHole(p, outers[o], *inner[h], blockers);
        }
    }
    return outers;
}

struct CellSlicer {
    const Mesh& mesh;
    const CellFaces& cellFaces;
    glm::dvec3 origin, normal;
    std::span<const float> values;
    FieldLocation location;

    glm::dvec3 position(Node n) const {
        return n < mesh.points.size() ? mesh.points[n] : faceCentroid(mesh, uint32_t(n - mesh.points.size()));
    }
    double distance(Node n) const { return glm::dot(position(n) - origin, normal); }
    double nodeValue(Node n) const {
        if (n < mesh.points.size()) return values[n];
        const uint32_t f = uint32_t(n - mesh.points.size());
        double sum = 0.0;
        for (const uint32_t* v = mesh.faceBegin(f); v != mesh.faceBegin(f) + mesh.faceSize(f); ++v) sum += values[*v];
        return sum / mesh.faceSize(f);
    }

    // Where the plane crosses edge (lo, hi) as a fraction from lo, computed from the lower
    // node so that both cells of the edge get the same bits.
    double crossingFraction(const EdgeKey& e) const {
        const double da = distance(e.lo), db = distance(e.hi);
        return da / (da - db);
    }
    glm::dvec3 crossingPoint(const EdgeKey& e) const {
        const glm::dvec3 a = position(e.lo);
        return a + crossingFraction(e) * (position(e.hi) - a);
    }
    double crossingValue(const EdgeKey& e, uint32_t cell) const {
        if (location == FieldLocation::Cell) return values[cell];
        const double w = crossingFraction(e);
        return (1.0 - w) * nodeValue(e.lo) + w * nodeValue(e.hi);
    }

    // Appends the segment where triangle (n0, n1, n2), wound with its normal out of the cell,
    // crosses the plane, directed so that the cell lies to its left seen from the plane's normal
    // side: outer section boundaries run counter-clockwise, the boundaries of holes clockwise.
    void cutTriangle(Node n0, Node n1, Node n2, std::vector<Segment>& segments) const {
        const Node n[3] = {n0, n1, n2};
        bool positive[3];
        for (int i = 0; i < 3; ++i) positive[i] = distance(n[i]) >= 0.0;
        EdgeKey crossed[2];
        int count = 0;
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3;
            if (positive[i] != positive[j]) crossed[count++] = {std::min(n[i], n[j]), std::max(n[i], n[j])};
        }
        if (count != 2) return;
        const glm::dvec3 outward = glm::cross(position(n1) - position(n0), position(n2) - position(n0));
        if (glm::dot(glm::cross(normal, outward), crossingPoint(crossed[1]) - crossingPoint(crossed[0])) >= 0.0)
            segments.push_back({crossed[0], crossed[1]});
        else
            segments.push_back({crossed[1], crossed[0]});
    }

    std::vector<Segment> cellSegments(uint32_t cell) const {
        std::vector<Segment> segments;
        for (uint32_t k = cellFaces.offsets[cell]; k < cellFaces.offsets[cell + 1]; ++k) {
            const uint32_t f = cellFaces.faces[k];
            const uint32_t size = mesh.faceSize(f);
            const uint32_t* v = mesh.faceBegin(f);
            // Faces wind with their normal out of the owner; the neighbour sees them reversed.
            const bool outward = mesh.owner[f] == int32_t(cell);
            auto cut = [&](Node a, Node b, Node c) { outward ? cutTriangle(a, b, c, segments) : cutTriangle(a, c, b, segments); };
            if (size <= tsfsl::kMaxPlainVertices) {
                for (uint32_t i = 1; i + 1 < size; ++i) cut(v[0], v[i], v[i + 1]);
            } else {
                const Node centre = mesh.points.size() + f;
                for (uint32_t i = 0; i < size; ++i) cut(centre, v[i], v[(i + 1) % size]);
            }
        }
        return segments;
    }

    // Chains the directed segments into closed loops; false when one does not close.
    static bool chainLoops(std::vector<Segment> segments, std::vector<std::vector<EdgeKey>>& loops) {
        while (!segments.empty()) {
            std::vector<EdgeKey> loop{segments.back().a};
            EdgeKey current = segments.back().b;
            segments.pop_back();
            while (!(current == loop.front())) {
                loop.push_back(current);
                auto next = std::find_if(segments.begin(), segments.end(), [&](const Segment& s) { return s.a == current; });
                if (next == segments.end()) return false;
                current = next->b;
                *next = segments.back();
                segments.pop_back();
            }
            loops.push_back(std::move(loop));
        }
        return true;
    }

    // Appends the cell's section polygons (holes bridged into the loop around them) as
    // triangles; false when the section is open.
    bool slice(uint32_t cell, SliceGeometry& out) const {
        std::vector<Segment> segments = cellSegments(cell);
        if (segments.empty()) return true;
        ++out.cutCells;
        std::vector<std::vector<EdgeKey>> loops;
        if (!chainLoops(std::move(segments), loops)) return false;
        const glm::dvec3 n = glm::normalize(normal);
        const glm::dvec3 u = glm::normalize(glm::cross(std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), n));
        const glm::dvec3 w = glm::cross(n, u);
        SectionPoints points;
        std::vector<std::vector<uint32_t>> rings;
        for (const std::vector<EdgeKey>& loop : loops) {
            std::vector<uint32_t> ring;
            for (const EdgeKey& key : loop) {
                const glm::dvec3 p = crossingPoint(key);
                ring.push_back(uint32_t(points.world.size()));
                points.world.push_back(p);
                points.values.push_back(crossingValue(key, cell));
                points.planar.emplace_back(glm::dot(p - origin, u), glm::dot(p - origin, w));
            }
            rings.push_back(std::move(ring));
        }
        for (const std::vector<uint32_t>& polygon : withHolesBridged(points.planar, rings)) {
            std::vector<glm::dvec2> planar;
            for (uint32_t i : polygon) planar.push_back(points.planar[i]);
            for (uint32_t corner : triangulatePolygon(planar)) {
                out.positions.emplace_back(points.world[polygon[corner]]);
                out.values.push_back(float(points.values[polygon[corner]]));
            }
            for (size_t t = 0; t + 2 < polygon.size(); ++t) out.cells.push_back(cell);
        }
        return true;
    }
};

}  // namespace

std::vector<uint32_t> triangulatePolygon(std::span<const glm::dvec2> polygon) {
    std::vector<uint32_t> remaining(polygon.size());
    for (uint32_t i = 0; i < remaining.size(); ++i) remaining[i] = i;
    double area = 0.0;
    for (size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
        area += a.x * b.y - a.y * b.x;
    }
    if (area < 0.0) std::reverse(remaining.begin(), remaining.end());  // counter-clockwise from here on
    std::vector<uint32_t> triangles;
    while (remaining.size() > 3) {
        const size_t n = remaining.size();
        size_t ear = n;
        for (size_t i = 0; i < n && ear == n; ++i) {
            const glm::dvec2& a = polygon[remaining[(i + n - 1) % n]];
            const glm::dvec2& b = polygon[remaining[i]];
            const glm::dvec2& c = polygon[remaining[(i + 1) % n]];
            if (cross(a, b, c) <= 0.0) continue;  // reflex or collinear: not an ear
            bool empty = true;
            for (size_t j = 0; j < n && empty; ++j) {
                const glm::dvec2& p = polygon[remaining[j]];
                if (j == i || j == (i + n - 1) % n || j == (i + 1) % n || p == a || p == b || p == c) continue;
                empty = !insideTriangle(p, a, b, c);
            }
            if (empty) ear = i;
        }
        // A degenerate polygon (every corner collinear or touching) still gets n - 2
        // triangles, so callers can count on them; they have no area.
        if (ear == n) ear = 0;
        triangles.insert(triangles.end(), {remaining[(ear + n - 1) % n], remaining[ear], remaining[(ear + 1) % n]});
        remaining.erase(remaining.begin() + long(ear));
    }
    if (remaining.size() == 3) triangles.insert(triangles.end(), remaining.begin(), remaining.end());
    return triangles;
}

SliceGeometry sliceMesh(const Mesh& mesh, const Plane& plane, std::span<const float> values, FieldLocation location) {
    if (glm::dot(plane.normal, plane.normal) == 0.0) throw std::invalid_argument("a slice plane needs a non-zero normal");
    const size_t expected = location == FieldLocation::Cell ? mesh.cellCount : mesh.points.size();
    if (values.size() != expected)
        throw std::invalid_argument("sliceMesh: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(expected) + (location == FieldLocation::Cell ? " cells" : " points"));
    const CellFaces cellFaces = CellFaces::build(mesh);
    const CellSlicer slicer{mesh, cellFaces, plane.origin, plane.normal, values, location};
    std::vector<SliceGeometry> parts(parallelRanges(mesh.cellCount, 4096));
    parallelFor(
        mesh.cellCount,
        [&](size_t begin, size_t end, size_t part) {
            for (size_t c = begin; c < end; ++c)
                if (!slicer.slice(uint32_t(c), parts[part])) ++parts[part].openSections;
        },
        4096);
    SliceGeometry slice;
    for (SliceGeometry& part : parts) {
        slice.positions.insert(slice.positions.end(), part.positions.begin(), part.positions.end());
        slice.values.insert(slice.values.end(), part.values.begin(), part.values.end());
        slice.cells.insert(slice.cells.end(), part.cells.begin(), part.cells.end());
        slice.cutCells += part.cutCells;
        slice.openSections += part.openSections;
    }
    return slice;
}

}  // namespace facetray::mesh
