// A brick's submesh: chosen cells of a mesh as a standalone mesh with local indices. Faces
// whose other cell is not chosen become boundary faces of the submesh (turned, if needed,
// so that their owner is the chosen cell), and the maps back to the whole mesh are kept so
// that point and cell fields can be gathered per brick.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace facetray::mesh::bricks {

struct Submesh {
    Mesh mesh;                           // local points, faces and cells (no fields)
    std::vector<uint32_t> globalCells;   // local cell -> mesh cell
    std::vector<uint32_t> globalPoints;  // local point -> mesh point
    std::vector<uint32_t> globalFaces;   // local face -> mesh face
};

// cells: distinct mesh cell indices; their order gives the local cell order.
Submesh extractSubmesh(const Mesh& mesh, const CellFaces& cellFaces, std::span<const uint32_t> cells);

}  // namespace facetray::mesh::bricks
