// The perturbed structured hex grid every generator starts from, and its faces.
//
// Point (i, j, k) starts at (i, j, k) * spacing and moves by up to `perturbation` spacings
// along each axis on which it is not on the box boundary, so the box faces stay planar.
// Face (axis, i, j, k) is the quad at grid coordinate i (j, k) across `axis`; its vertices run
// so that the right-hand normal points along +axis, from its low cell to its high cell.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/generators/generator_spec.h"
#include "mesh/mesh.h"

namespace facetray::mesh::generators {

// Deterministic uniform number in [0, 1) for (seed, index): a hash, so any point can be
// computed on its own.
double unitRandom(uint64_t seed, uint64_t index);

struct BoxGrid {
    uint32_t n[3] = {1, 1, 1};
    glm::dvec3 size{1.0};
    double perturbation = 0.0;
    uint64_t seed = 1;

    // nx, ny, nz, perturbation (0 .. maxPerturbation), seed, sx, sy, sz from the spec.
    static BoxGrid fromSpec(GeneratorSpec& spec, int64_t defaultCells, double defaultPerturbation, double maxPerturbation);

    uint64_t cellCount() const { return uint64_t(n[0]) * n[1] * n[2]; }
    uint64_t pointCount() const { return uint64_t(n[0] + 1) * (n[1] + 1) * (n[2] + 1); }
    uint32_t cell(uint32_t i, uint32_t j, uint32_t k) const { return i + n[0] * (j + n[1] * k); }
    uint32_t point(uint32_t i, uint32_t j, uint32_t k) const { return i + (n[0] + 1) * (j + (n[1] + 1) * k); }
    glm::dvec3 spacing() const { return size / glm::dvec3(n[0], n[1], n[2]); }

    std::vector<glm::dvec3> points() const;

    // The quad's vertices, normal along +axis; (i, j, k) indexes points along the axis and
    // cells across it.
    std::array<uint32_t, 4> faceVertices(int axis, uint32_t i, uint32_t j, uint32_t k) const;
    // The cells below and above face (axis, i, j, k) along the axis, kNoCell outside the box.
    std::array<int32_t, 2> faceCells(int axis, uint32_t i, uint32_t j, uint32_t k) const;

    // Calls fn(axis, i, j, k) for every face, internal and boundary.
    template <typename Fn>
    void forEachFace(Fn&& fn) const {
        for (int axis = 0; axis < 3; ++axis) {
            uint32_t m[3] = {n[0], n[1], n[2]};
            ++m[axis];
            for (uint32_t k = 0; k < m[2]; ++k)
                for (uint32_t j = 0; j < m[1]; ++j)
                    for (uint32_t i = 0; i < m[0]; ++i) fn(axis, i, j, k);
        }
    }
};

// The six box sides as patches: xmin, xmax, ymin, ymax, zmin, zmax (index = 2 * axis + high).
inline constexpr const char* kBoxPatchNames[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

}  // namespace facetray::mesh::generators
