#include "mesh/generators/generators.h"

#include <utility>

#include "mesh/cell_builder.h"
#include "mesh/generators/box_grid.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh::generators {
namespace {

// How one hex of the box is split. Faces between two hexes agree: a face is either one quad
// on both sides or two triangles split along the same diagonal (from its lowest to its
// highest grid corner) on both sides.
enum class Split { Hex, Pyramids, Prisms, Tets };

Split splitOf(const BoxGrid& grid, uint32_t i, uint32_t /*j*/, uint32_t k) {
    if (i < grid.n[0] / 4) return Split::Hex;
    if (i < grid.n[0] / 2) return Split::Pyramids;
    return k < grid.n[2] / 2 ? Split::Prisms : Split::Tets;
}

// Whether a hex of this split cuts its face across `axis` into two triangles.
bool splitsFace(Split split, int axis) { return split == Split::Tets || (split == Split::Prisms && axis == 2); }

}  // namespace

Mesh generateMixed(GeneratorSpec& spec) {
    // Beyond 0.2 spacings of jitter some tetrahedra of the split hexes turn inside out.
    const BoxGrid grid = BoxGrid::fromSpec(spec, 12, 0.2, 0.2);
    spec.rejectUnknownKeys();
    if (grid.cellCount() * 12 > uint64_t(INT32_MAX)) throw MeshError(spec.text() + ": asks for more than 2^31 cells.");

    std::vector<glm::dvec3> points = grid.points();
    CellBuilder builder(spec.text());
    builder.reserve(uint32_t(grid.cellCount() * 4), grid.cellCount() * 40);
    for (uint32_t k = 0; k < grid.n[2]; ++k)
        for (uint32_t j = 0; j < grid.n[1]; ++j)
            for (uint32_t i = 0; i < grid.n[0]; ++i) {
                // corner[b]: bit 0 = +x, bit 1 = +y, bit 2 = +z
                uint32_t corner[8];
                for (uint32_t b = 0; b < 8; ++b) corner[b] = grid.point(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
                const Split split = splitOf(grid, i, j, k);
                if (split == Split::Hex) {
                    const uint32_t hex[8] = {corner[0], corner[1], corner[3], corner[2], corner[4], corner[5], corner[7], corner[6]};
                    builder.addCell(VtkCellType::Hexahedron, hex);
                } else if (split == Split::Prisms) {
                    const uint32_t a[6] = {corner[0], corner[3], corner[1], corner[4], corner[7], corner[5]};
                    const uint32_t b[6] = {corner[0], corner[2], corner[3], corner[4], corner[6], corner[7]};
                    builder.addCell(VtkCellType::Wedge, a);
                    builder.addCell(VtkCellType::Wedge, b);
                } else if (split == Split::Tets) {
                    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
                    for (const auto& p : perms) {
                        const uint32_t b1 = 1u << p[0], b2 = b1 | (1u << p[1]);
                        const uint32_t tet[4] = {corner[0], corner[b1], corner[b2], corner[7]};
                        builder.addCell(VtkCellType::Tetra, tet);
                    }
                } else {
                    glm::dvec3 centre(0.0);
                    for (uint32_t b = 0; b < 8; ++b) centre += points[corner[b]] / 8.0;
                    const uint32_t apex = uint32_t(points.size());
                    points.push_back(centre);
                    const uint32_t cellIndex[3] = {i, j, k};
                    for (int axis = 0; axis < 3; ++axis)
                        for (uint32_t high = 0; high < 2; ++high) {
                            uint32_t f[3] = {i, j, k};
                            f[axis] += high;
                            auto quad = grid.faceVertices(axis, f[0], f[1], f[2]);  // normal along +axis
                            if (high) std::swap(quad[1], quad[3]);                  // base normal toward the apex
                            uint32_t other[3] = {cellIndex[0], cellIndex[1], cellIndex[2]};
                            bool splitFace = false;
                            if (high ? other[axis] + 1 < grid.n[axis] : other[axis] > 0) {
                                other[axis] = high ? other[axis] + 1 : other[axis] - 1;
                                splitFace = splitsFace(splitOf(grid, other[0], other[1], other[2]), axis);
                            }
                            if (!splitFace) {
                                const uint32_t pyramid[5] = {quad[0], quad[1], quad[2], quad[3], apex};
                                builder.addCell(VtkCellType::Pyramid, pyramid);
                                continue;
                            }
                            // Split along the diagonal through the face's lowest and highest corners,
                            // which are quad[0] and quad[2].
                            const uint32_t t1[4] = {quad[0], quad[1], quad[2], apex};
                            const uint32_t t2[4] = {quad[0], quad[2], quad[3], apex};
                            builder.addCell(VtkCellType::Tetra, t1);
                            builder.addCell(VtkCellType::Tetra, t2);
                        }
                }
            }
    return builder.finish(std::move(points));
}

}  // namespace facetray::mesh::generators
