#include "mesh/generators/generators.h"

#include "mesh/generators/box_grid.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh::generators {

Mesh generateHexBox(GeneratorSpec& spec) {
    const BoxGrid grid = BoxGrid::fromSpec(spec, 16, 0.2, 0.4);
    spec.rejectUnknownKeys();
    if (grid.cellCount() > uint64_t(INT32_MAX)) throw MeshError(spec.text() + ": asks for more than 2^31 cells.");

    Mesh mesh;
    mesh.sourceName = spec.text();
    mesh.points = grid.points();
    mesh.cellCount = uint32_t(grid.cellCount());
    grid.forEachFace([&](int axis, uint32_t i, uint32_t j, uint32_t k) {
        const auto cells = grid.faceCells(axis, i, j, k);
        if (cells[0] != kNoCell && cells[1] != kNoCell) mesh.addFace(grid.faceVertices(axis, i, j, k).data(), 4, cells[0], cells[1]);
    });
    for (int side = 0; side < 6; ++side) {
        const int axis = side / 2;
        const bool high = side % 2;
        BoundaryPatch patch{kBoxPatchNames[side], "patch", mesh.faceCount(), 0};
        grid.forEachFace([&](int a, uint32_t i, uint32_t j, uint32_t k) {
            const uint32_t index[3] = {i, j, k};
            if (a != axis || index[axis] != (high ? grid.n[axis] : 0)) return;
            auto v = grid.faceVertices(a, i, j, k);
            const auto cells = grid.faceCells(a, i, j, k);
            if (!high) std::swap(v[1], v[3]);  // the low side's normal points along -axis, out of its cell
            mesh.addFace(v.data(), 4, high ? cells[0] : cells[1], kNoCell);
            ++patch.size;
        });
        mesh.patches.push_back(patch);
    }
    return mesh;
}

}  // namespace facetray::mesh::generators
