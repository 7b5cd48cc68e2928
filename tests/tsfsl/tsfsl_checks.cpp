#include "tsfsl/tsfsl_checks.h"

#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "mesh/geometry.h"
#include "mesh/tsfsl/layout.h"
#include "mesh/tsfsl/traversal.h"

namespace facetray::tsfsl_test {
using namespace mesh;
using namespace mesh::tsfsl;

uint64_t countStoredLinks(const PackedTsfsl& packed) {
    uint64_t links = 0;
    uint32_t address = 0;
    while (address < packed.words.size()) {
        const uint32_t header = packed.words[address];
        if (linkOf(header) != kNoLink) ++links;
        address = afterFace(address, header);
        if (isLast(header)) {
            ++links;       // the terminator's front link
            address += 2;  // terminator and cell index
        }
    }
    return links;
}

namespace {

std::vector<uint32_t> storedVertices(const Mesh& mesh, const FaceSequences& s, uint32_t f) {
    std::vector<uint32_t> v(mesh.faceBegin(f), mesh.faceBegin(f) + mesh.faceSize(f));
    if (s.reversed[f]) std::reverse(v.begin(), v.end());
    return v;
}

void expectSequencesCoverEveryFaceOnce(const Mesh& mesh, const FaceSequences& s) {
    std::vector<uint32_t> seen(mesh.faceCount(), 0);
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        EXPECT_GT(s.count(c), 0u) << "cell " << c << " has an empty face sequence";
        for (uint32_t k = s.offsets[c]; k < s.offsets[c + 1]; ++k) {
            ++seen[s.faces[k]];
            EXPECT_EQ(s.frontCell[s.faces[k]], static_cast<int32_t>(c));
        }
    }
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        EXPECT_EQ(seen[f], 1u) << "face " << f << " is in " << seen[f] << " sequences";
        // The orientation only swaps which of the two cells is in front.
        const bool kept = s.frontCell[f] == mesh.neighbour[f] && s.backCell[f] == mesh.owner[f];
        const bool turned = s.frontCell[f] == mesh.owner[f] && s.backCell[f] == mesh.neighbour[f];
        EXPECT_TRUE(s.reversed[f] ? turned : kept) << "face " << f;
        if (mesh.isBoundaryFace(f)) {
            EXPECT_EQ(s.backCell[f], kNoCell) << "boundary face " << f << " faces away";
        }
    }
}

// With faces in their stored orientation (normal into the cell in front), each cell's surface
// turned outward uses every edge exactly once in each direction.
void expectOrientationClosesEveryCell(const Mesh& mesh, const FaceSequences& s, const CellFaces& cellFaces) {
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        std::map<std::pair<uint32_t, uint32_t>, int> edges;
        for (uint32_t k = cellFaces.offsets[c]; k < cellFaces.offsets[c + 1]; ++k) {
            const uint32_t f = cellFaces.faces[k];
            std::vector<uint32_t> v = storedVertices(mesh, s, f);
            if (s.frontCell[f] == static_cast<int32_t>(c)) std::reverse(v.begin(), v.end());
            for (size_t i = 0; i < v.size(); ++i) ++edges[{v[i], v[(i + 1) % v.size()]}];
        }
        for (const auto& [edge, count] : edges) {
            EXPECT_EQ(count, 1) << "cell " << c << " edge " << edge.first << "-" << edge.second;
            EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "cell " << c << " is open after orientation";
        }
    }
}

void expectFaceGeometry(const Mesh& mesh, const FaceSequences& s, const PackedTsfsl& p) {
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        const tsfsl::FaceGeometry g = tsfsl::faceGeometry(p.words, p.faceAddress[f]);
        const std::vector<uint32_t> expected = storedVertices(mesh, s, f);
        ASSERT_EQ(std::vector<uint32_t>(g.ring.begin(), g.ring.end()), expected) << "face " << f;
        EXPECT_EQ(g.fan, mesh.faceSize(f) > kMaxPlainVertices);
        if (!g.fan) continue;
        ASSERT_GE(g.centroid, p.pointCount);
        ASSERT_LT(g.centroid, p.vertexCount());
        const glm::dvec3 centroid(p.vertices[3 * g.centroid], p.vertices[3 * g.centroid + 1],
                                  p.vertices[3 * g.centroid + 2]);
        EXPECT_NEAR(glm::distance(centroid, faceCentroid(mesh, f)), 0.0, 1e-5) << "face " << f;
        for (uint32_t v : g.ring) {
            const glm::dvec3 q(p.vertices[3 * v], p.vertices[3 * v + 1], p.vertices[3 * v + 2]);
            EXPECT_LE(glm::dot(q - centroid, q - centroid), static_cast<double>(g.radiusSquared)) << "face " << f;
        }
    }
}

// Enumerating from every face of a cell, on its side, yields exactly the model's face list,
// with the right flags, the right cell index, and stepping across reaches the neighbour.
void expectTraversalMatchesModel(const Mesh& mesh, const FaceSequences& s, const PackedTsfsl& p,
                                 const CellFaces& cellFaces) {
    std::map<uint32_t, uint32_t> faceAt;
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) faceAt[p.faceAddress[f]] = f;
    for (uint32_t c = 0; c < mesh.cellCount; ++c) {
        std::vector<uint32_t> expected(cellFaces.faces.begin() + cellFaces.offsets[c],
                                       cellFaces.faces.begin() + cellFaces.offsets[c + 1]);
        std::sort(expected.begin(), expected.end());
        for (uint32_t f : expected) {
            const FaceRef start{p.faceAddress[f], s.frontCell[f] == static_cast<int32_t>(c)};
            const std::vector<FaceRef> cycle = facesOfCell(p.words, start);
            std::vector<uint32_t> found;
            for (const FaceRef& r : cycle) {
                ASSERT_TRUE(faceAt.count(r.address)) << "cell " << c << " links to " << r.address << ", not a face";
                const uint32_t g = faceAt[r.address];
                found.push_back(g);
                EXPECT_EQ(r.cellInFront, s.frontCell[g] == static_cast<int32_t>(c)) << "cell " << c << " face " << g;
            }
            std::sort(found.begin(), found.end());
            ASSERT_EQ(found, expected) << "cell " << c << " enumerated from face " << f;
            EXPECT_EQ(cellIndexOf(p.words, start), c);
        }
        EXPECT_EQ(cellIndexOf(p.words, {p.cellAddress[c], true}), c);
    }
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) {
        const std::optional<FaceRef> behind = stepAcross(p.words, {p.faceAddress[f], true});
        if (s.backCell[f] == kNoCell) {
            EXPECT_FALSE(behind.has_value()) << "boundary face " << f << " leads somewhere";
        } else {
            ASSERT_TRUE(behind.has_value()) << "face " << f;
            EXPECT_EQ(cellIndexOf(p.words, *behind), static_cast<uint32_t>(s.backCell[f])) << "face " << f;
            const std::optional<FaceRef> back = stepAcross(p.words, *behind);
            ASSERT_TRUE(back.has_value());
            EXPECT_EQ(cellIndexOf(p.words, *back), static_cast<uint32_t>(s.frontCell[f])) << "face " << f;
        }
    }
}

}  // namespace

void expectConsistentTsfsl(const Mesh& mesh, const FaceSequences& s, const PackedTsfsl& p) {
    const CellFaces cellFaces = CellFaces::build(mesh);
    expectSequencesCoverEveryFaceOnce(mesh, s);
    expectOrientationClosesEveryCell(mesh, s, cellFaces);
    expectFaceGeometry(mesh, s, p);
    expectTraversalMatchesModel(mesh, s, p, cellFaces);
    uint64_t interior = 0;
    for (uint32_t f = 0; f < mesh.faceCount(); ++f) interior += mesh.isBoundaryFace(f) ? 0 : 1;
    EXPECT_EQ(countStoredLinks(p), interior + mesh.cellCount) << "TSFSL stores f + c links (§2.4.1.2)";
}

}  // namespace facetray::tsfsl_test
