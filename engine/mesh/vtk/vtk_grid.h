// What both VTK readers decode a file into, before it becomes a face-based Mesh.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace facetray::mesh::vtk {

struct VtkArray {
    std::string name;
    int components = 1;
    std::vector<double> values;  // components interleaved
};

struct VtkGrid {
    std::vector<glm::dvec3> points;
    std::vector<int64_t> cellTypes;  // VTK type codes, one per cell
    // Cell c's point ids are connectivity[cellOffsets[c] .. cellOffsets[c + 1]).
    std::vector<int64_t> cellOffsets{0};
    std::vector<int64_t> connectivity;
    // Polyhedron c's face stream (face count, then per face its size and point ids) is
    // faceStream[faceStreamOffsets[c] .. faceStreamOffsets[c + 1]); empty for other cells.
    std::vector<int64_t> faceStreamOffsets{0};
    std::vector<int64_t> faceStream;
    std::vector<VtkArray> pointArrays;
    std::vector<VtkArray> cellArrays;

    size_t cellCount() const { return cellTypes.size(); }
};

// Builds the cells into faces, offers the arrays of 1 or 3 components as fields at time
// "0" and validates the mesh. Throws MeshError naming sourceName and the cell for
// unsupported cell types, point ids out of range and malformed face streams.
Mesh buildMesh(VtkGrid grid, const std::string& sourceName);

}  // namespace facetray::mesh::vtk
