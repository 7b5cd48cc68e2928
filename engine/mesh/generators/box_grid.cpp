#include "mesh/generators/box_grid.h"

#include <cmath>

namespace facetray::mesh::generators {

double unitRandom(uint64_t seed, uint64_t index) {
    // splitmix64 of the pair
    uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * (1.0 / 9007199254740992.0);
}

BoxGrid BoxGrid::fromSpec(GeneratorSpec& spec, int64_t defaultCells, double defaultPerturbation, double maxPerturbation) {
    BoxGrid grid;
    grid.n[0] = uint32_t(spec.integer("nx", defaultCells, 1, 2048));
    grid.n[1] = uint32_t(spec.integer("ny", defaultCells, 1, 2048));
    grid.n[2] = uint32_t(spec.integer("nz", defaultCells, 1, 2048));
    grid.perturbation = spec.real("perturbation", defaultPerturbation, 0.0, maxPerturbation);
    grid.seed = uint64_t(spec.integer("seed", 1, 0, INT64_MAX));
    grid.size = {spec.real("sx", 1.0, 1e-9, 1e9), spec.real("sy", 1.0, 1e-9, 1e9), spec.real("sz", 1.0, 1e-9, 1e9)};
    return grid;
}

std::vector<glm::dvec3> BoxGrid::points() const {
    std::vector<glm::dvec3> result(pointCount());
    const glm::dvec3 h = spacing();
    for (uint32_t k = 0; k <= n[2]; ++k)
        for (uint32_t j = 0; j <= n[1]; ++j)
            for (uint32_t i = 0; i <= n[0]; ++i) {
                const uint32_t id = point(i, j, k);
                const uint32_t index[3] = {i, j, k};
                glm::dvec3 p(i * h.x, j * h.y, k * h.z);
                for (int a = 0; a < 3; ++a)
                    if (index[a] > 0 && index[a] < n[a])
                        p[a] += (2.0 * unitRandom(seed, 3ull * id + a) - 1.0) * perturbation * h[a];
                result[id] = p;
            }
    return result;
}

std::array<uint32_t, 4> BoxGrid::faceVertices(int axis, uint32_t i, uint32_t j, uint32_t k) const {
    switch (axis) {
        case 0: return {point(i, j, k), point(i, j + 1, k), point(i, j + 1, k + 1), point(i, j, k + 1)};
        case 1: return {point(i, j, k), point(i, j, k + 1), point(i + 1, j, k + 1), point(i + 1, j, k)};
        default: return {point(i, j, k), point(i + 1, j, k), point(i + 1, j + 1, k), point(i, j + 1, k)};
    }
}

std::array<int32_t, 2> BoxGrid::faceCells(int axis, uint32_t i, uint32_t j, uint32_t k) const {
    uint32_t c[3] = {i, j, k};
    std::array<int32_t, 2> result{kNoCell, kNoCell};
    if (c[axis] < n[axis]) result[1] = int32_t(cell(c[0], c[1], c[2]));
    if (c[axis] > 0) {
        --c[axis];
        result[0] = int32_t(cell(c[0], c[1], c[2]));
    }
    return result;
}

}  // namespace facetray::mesh::generators
