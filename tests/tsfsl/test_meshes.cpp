#include "tsfsl/test_meshes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

namespace facetray::tsfsl_test {
using mesh::kNoCell;
using mesh::Mesh;

namespace {

std::vector<glm::dvec3> gridPoints(uint32_t nx, uint32_t ny, uint32_t nz, double jitter, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::vector<glm::dvec3> points;
    for (uint32_t k = 0; k <= nz; ++k)
        for (uint32_t j = 0; j <= ny; ++j)
            for (uint32_t i = 0; i <= nx; ++i) {
                glm::dvec3 p(i, j, k);
                const bool inside = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
                if (inside) p += glm::dvec3(u(rng), u(rng), u(rng));
                points.push_back(p);
            }
    return points;
}

double signedVolume(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    return glm::dot(glm::cross(b - a, c - a), d - a) / 6.0;
}

}  // namespace

Mesh hexBlock(uint32_t nx, uint32_t ny, uint32_t nz, double jitter, uint32_t seed) {
    Mesh m;
    m.sourceName = "hexBlock";
    m.points = gridPoints(nx, ny, nz, jitter, seed);
    m.cellCount = nx * ny * nz;
    auto point = [&](uint32_t i, uint32_t j, uint32_t k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    auto cell = [&](int64_t i, int64_t j, int64_t k) -> int32_t {
        if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return kNoCell;
        return static_cast<int32_t>(i + nx * (j + ny * k));
    };
    // Faces normal to axis a at grid plane index; the vertex order gives a +a normal.
    for (uint32_t k = 0; k <= nz; ++k)
        for (uint32_t j = 0; j <= ny; ++j)
            for (uint32_t i = 0; i <= nx; ++i) {
                struct Candidate {
                    bool exists;
                    int32_t lower, upper;
                    std::array<uint32_t, 4> v;
                };
                const Candidate candidates[3] = {
                    {j < ny && k < nz,
                     cell(i - 1, j, k),
                     cell(i, j, k),
                     {point(i, j, k), point(i, j + 1, k), point(i, j + 1, k + 1), point(i, j, k + 1)}},
                    {i < nx && k < nz,
                     cell(i, j - 1, k),
                     cell(i, j, k),
                     {point(i, j, k), point(i, j, k + 1), point(i + 1, j, k + 1), point(i + 1, j, k)}},
                    {i < nx && j < ny,
                     cell(i, j, k - 1),
                     cell(i, j, k),
                     {point(i, j, k), point(i + 1, j, k), point(i + 1, j + 1, k), point(i, j + 1, k)}},
                };
                for (Candidate c : candidates) {
                    if (!c.exists) continue;
                    if (c.lower == kNoCell) {  // boundary at the low side: outward is -a
                        std::reverse(c.v.begin(), c.v.end());
                        m.addFace(c.v.data(), 4, c.upper, kNoCell);
                    } else {
                        m.addFace(c.v.data(), 4, c.lower, c.upper);
                    }
                }
            }
    return m;
}

Mesh meshFromTets(std::vector<glm::dvec3> points, const std::vector<std::array<uint32_t, 4>>& tets) {
    Mesh m;
    m.sourceName = "meshFromTets";
    m.cellCount = static_cast<uint32_t>(tets.size());
    std::map<std::array<uint32_t, 3>, uint32_t> faceByKey;
    for (uint32_t c = 0; c < tets.size(); ++c) {
        std::array<uint32_t, 4> t = tets[c];
        if (signedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0) std::swap(t[0], t[1]);
        // Outward faces of a positively oriented tet.
        const std::array<std::array<uint32_t, 3>, 4> faces = {
            {{t[0], t[2], t[1]}, {t[0], t[1], t[3]}, {t[1], t[2], t[3]}, {t[0], t[3], t[2]}}};
        for (const auto& face : faces) {
            std::array<uint32_t, 3> key = face;
            std::sort(key.begin(), key.end());
            auto [it, inserted] = faceByKey.try_emplace(key, m.faceCount());
            if (inserted)
                m.addFace(face.data(), 3, static_cast<int32_t>(c), kNoCell);
            else
                m.neighbour[it->second] = static_cast<int32_t>(c);
        }
    }
    m.points = std::move(points);
    return m;
}

Mesh tetBlock(uint32_t nx, uint32_t ny, uint32_t nz, double jitter, uint32_t seed) {
    std::vector<glm::dvec3> points = gridPoints(nx, ny, nz, jitter, seed);
    auto point = [&](uint32_t i, uint32_t j, uint32_t k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    std::vector<std::array<uint32_t, 4>> tets;
    std::array<int, 3> axes = {0, 1, 2};
    for (uint32_t k = 0; k < nz; ++k)
        for (uint32_t j = 0; j < ny; ++j)
            for (uint32_t i = 0; i < nx; ++i) {
                std::sort(axes.begin(), axes.end());
                do {
                    std::array<uint32_t, 3> at = {i, j, k};
                    std::array<uint32_t, 4> tet{};
                    tet[0] = point(at[0], at[1], at[2]);
                    for (int s = 0; s < 3; ++s) {
                        ++at[axes[s]];
                        tet[s + 1] = point(at[0], at[1], at[2]);
                    }
                    tets.push_back(tet);
                } while (std::next_permutation(axes.begin(), axes.end()));
            }
    Mesh m = meshFromTets(std::move(points), tets);
    m.sourceName = "tetBlock";
    return m;
}

Mesh prismStack(uint32_t sides, uint32_t layers) {
    Mesh m;
    m.sourceName = "prismStack";
    m.cellCount = layers;
    for (uint32_t l = 0; l <= layers; ++l)
        for (uint32_t s = 0; s < sides; ++s) {
            const double a = 2.0 * std::numbers::pi * s / sides;
            const double wobble = l > 0 && l < layers ? 0.15 * ((s % 2) ? 1.0 : -1.0) : 0.0;
            m.points.emplace_back(std::cos(a), std::sin(a), l + wobble);
        }
    auto ring = [&](uint32_t l, uint32_t s) { return l * sides + s % sides; };
    for (uint32_t l = 0; l <= layers; ++l) {
        std::vector<uint32_t> polygon;  // counter-clockwise seen from +z: normal +z
        for (uint32_t s = 0; s < sides; ++s) polygon.push_back(ring(l, s));
        if (l == 0) {
            std::reverse(polygon.begin(), polygon.end());
            m.addFace(polygon.data(), sides, 0, kNoCell);
        } else if (l == layers) {
            m.addFace(polygon.data(), sides, static_cast<int32_t>(l - 1), kNoCell);
        } else {
            m.addFace(polygon.data(), sides, static_cast<int32_t>(l - 1), static_cast<int32_t>(l));
        }
    }
    for (uint32_t l = 0; l < layers; ++l)
        for (uint32_t s = 0; s < sides; ++s) {
            const uint32_t quad[4] = {ring(l, s), ring(l, s + 1), ring(l + 1, s + 1), ring(l + 1, s)};
            m.addFace(quad, 4, static_cast<int32_t>(l), kNoCell);
        }
    return m;
}

Mesh agglomerate(const Mesh& mesh, const std::vector<uint32_t>& group) {
    Mesh m;
    m.sourceName = mesh.sourceName + " agglomerated";
    m.points = mesh.points;
    m.cellCount = *std::max_element(group.begin(), group.end()) + 1;
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        const int32_t owner = static_cast<int32_t>(group[mesh.owner[f]]);
        const int32_t neighbour = mesh.isBoundaryFace(f) ? kNoCell : static_cast<int32_t>(group[mesh.neighbour[f]]);
        if (owner == neighbour) continue;
        m.addFace(mesh.faceBegin(f), mesh.faceSize(f), owner, neighbour);
    }
    return m;
}

void flipFaces(Mesh& mesh, const std::function<bool(uint32_t face)>& flip) {
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        if (mesh.isBoundaryFace(f) || !flip(f)) continue;
        std::swap(mesh.owner[f], mesh.neighbour[f]);
        std::reverse(mesh.faceVertices.begin() + mesh.faceOffsets[f],
                     mesh.faceVertices.begin() + mesh.faceOffsets[f + 1]);
    }
}

std::vector<glm::dvec3> cellVertexAverages(const Mesh& mesh) {
    std::vector<glm::dvec3> sum(mesh.cellCount, glm::dvec3(0.0));
    std::vector<double> count(mesh.cellCount, 0.0);
    for (uint32_t f = 0; f < mesh.faceCount(); ++f)
        for (const uint32_t* v = mesh.faceBegin(f); v != mesh.faceBegin(f) + mesh.faceSize(f); ++v) {
            sum[mesh.owner[f]] += mesh.points[*v];
            count[mesh.owner[f]] += 1;
            if (!mesh.isBoundaryFace(f)) {
                sum[mesh.neighbour[f]] += mesh.points[*v];
                count[mesh.neighbour[f]] += 1;
            }
        }
    for (uint32_t c = 0; c < mesh.cellCount; ++c) sum[c] /= count[c];
    return sum;
}

}  // namespace facetray::tsfsl_test
