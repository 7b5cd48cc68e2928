#include "mesh/vtk/vtk_grid.h"

#include <memory>

#include "mesh/cell_builder.h"
#include "mesh/mesh_error.h"
#include "mesh/validate.h"

namespace facetray::mesh::vtk {

namespace {

void addPolyhedron(CellBuilder& builder, const VtkGrid& grid, size_t cell, const std::string& sourceName,
                   std::vector<uint32_t>& faceOffsets, std::vector<uint32_t>& faceVertices) {
    const int64_t begin = grid.faceStreamOffsets[cell], end = grid.faceStreamOffsets[cell + 1];
    auto fail = [&](const std::string& what) {
        throw MeshError(sourceName + ": cell " + std::to_string(cell) + " (polyhedron): " + what);
    };
    if (begin == end) fail("the file gives no faces for it");
    const int64_t faceCount = grid.faceStream[begin];
    if (faceCount < 4 || faceCount > end - begin)
        fail("its face stream starts with a face count of " + std::to_string(faceCount) + ", which is not between 4 and " +
             std::to_string(end - begin));
    faceOffsets.assign(1, 0);
    faceVertices.clear();
    int64_t at = begin + 1;
    for (int64_t f = 0; f < faceCount; ++f) {
        if (at >= end) fail("its face stream ends after " + std::to_string(f) + " of its " + std::to_string(faceCount) + " faces");
        const int64_t size = grid.faceStream[at++];
        if (size < 3) fail("face " + std::to_string(f) + " has " + std::to_string(size) + " points; a face needs at least 3");
        if (size > end - at)
            fail("face " + std::to_string(f) + " claims " + std::to_string(size) + " points but the face stream ends after " +
                 std::to_string(end - at));
        for (int64_t k = 0; k < size; ++k, ++at) {
            const int64_t id = grid.faceStream[at];
            if (id < 0 || static_cast<uint64_t>(id) >= grid.points.size())
                fail("face " + std::to_string(f) + " refers to point " + std::to_string(id) + ", outside 0.." +
                     std::to_string(int64_t(grid.points.size()) - 1));
            faceVertices.push_back(static_cast<uint32_t>(id));
        }
        faceOffsets.push_back(static_cast<uint32_t>(faceVertices.size()));
    }
    if (at != end)
        fail("its face stream has " + std::to_string(end - at) + " entries beyond its " + std::to_string(faceCount) + " faces");
    builder.addPolyhedron(faceOffsets, faceVertices);
}

// A .vtu or .vtk file holds one time step.
const std::string kTime = "0";
// A cell array named like a point array gets this suffix, so both stay reachable by name.
const std::string kCellSuffix = "_cell";

FieldCatalog makeCatalog(VtkGrid& grid, const std::string& sourceName) {
    auto stored = std::make_shared<std::vector<FieldData>>();
    FieldCatalog catalog;
    auto take = [&](std::vector<VtkArray>& arrays, FieldLocation location) {
        for (VtkArray& array : arrays) {
            // Only scalars and 3-vectors are fields; tensors and 2-component arrays are not shown.
            if (array.components != 1 && array.components != 3) continue;
            FieldInfo info{catalog.find(array.name) ? array.name + kCellSuffix : array.name, location, array.components};
            std::vector<float> values(array.values.begin(), array.values.end());
            array.values = {};
            catalog.fields.push_back(info);
            stored->push_back(FieldData{std::move(info), kTime, std::move(values)});
        }
    };
    take(grid.pointArrays, FieldLocation::Point);
    take(grid.cellArrays, FieldLocation::Cell);
    catalog.timeSteps = {kTime};
    catalog.loader = [stored, sourceName](const Mesh&, const FieldInfo& field, const std::string& time) {
        for (const FieldData& data : *stored)
            if (data.info.name == field.name && time == kTime) return data;
        throw MeshError(sourceName + ": has no field '" + field.name + "' at time '" + time + "'");
    };
    return catalog;
}

}  // namespace

Mesh buildMesh(VtkGrid grid, const std::string& sourceName) {
    const size_t cells = grid.cellCount();
    if (cells == 0) throw MeshError(sourceName + ": has no cells");
    if (grid.cellOffsets.size() != cells + 1 || grid.faceStreamOffsets.size() != cells + 1)
        throw MeshError(sourceName + ": the cell arrays do not agree on the number of cells");
    CellBuilder builder(sourceName);
    builder.reserve(static_cast<uint32_t>(cells), grid.connectivity.size() * 3);
    std::vector<uint32_t> ids, faceOffsets, faceVertices;
    for (size_t c = 0; c < cells; ++c) {
        if (grid.cellOffsets[c] < 0 || grid.cellOffsets[c + 1] < grid.cellOffsets[c] ||
            static_cast<uint64_t>(grid.cellOffsets[c + 1]) > grid.connectivity.size())
            throw MeshError(sourceName + ": cell " + std::to_string(c) + " has offset " + std::to_string(grid.cellOffsets[c + 1]) +
                            " after " + std::to_string(grid.cellOffsets[c]) + ", not a range within the " +
                            std::to_string(grid.connectivity.size()) + " connectivity entries");
        if (grid.faceStreamOffsets[c] < 0 || grid.faceStreamOffsets[c + 1] < grid.faceStreamOffsets[c] ||
            static_cast<uint64_t>(grid.faceStreamOffsets[c + 1]) > grid.faceStream.size())
            throw MeshError(sourceName + ": cell " + std::to_string(c) + " has face offset " +
                            std::to_string(grid.faceStreamOffsets[c + 1]) + " after " + std::to_string(grid.faceStreamOffsets[c]) +
                            ", not a range within the " + std::to_string(grid.faceStream.size()) + " face stream entries");
        const std::optional<VtkCellType> type = vtkCellTypeFromCode(static_cast<int>(grid.cellTypes[c]));
        if (!type)
            throw MeshError(sourceName + ": cell " + std::to_string(c) + " has VTK cell type " +
                            std::to_string(grid.cellTypes[c]) +
                            ", which is not a tetra (10), voxel (11), hexahedron (12), wedge (13), pyramid (14) or polyhedron (42)");
        if (*type == VtkCellType::Polyhedron) {
            addPolyhedron(builder, grid, c, sourceName, faceOffsets, faceVertices);
            continue;
        }
        ids.clear();
        for (int64_t k = grid.cellOffsets[c]; k < grid.cellOffsets[c + 1]; ++k) {
            const int64_t id = grid.connectivity[k];
            if (id < 0 || static_cast<uint64_t>(id) >= grid.points.size())
                throw MeshError(sourceName + ": cell " + std::to_string(c) + " refers to point " + std::to_string(id) +
                                ", outside 0.." + std::to_string(int64_t(grid.points.size()) - 1));
            ids.push_back(static_cast<uint32_t>(id));
        }
        builder.addCell(*type, ids);
    }
    grid.connectivity = {};
    grid.faceStream = {};
    FieldCatalog catalog = makeCatalog(grid, sourceName);
    Mesh mesh = builder.finish(std::move(grid.points));
    mesh.fields = std::move(catalog);
    validateMesh(mesh);
    return mesh;
}

}  // namespace facetray::mesh::vtk
