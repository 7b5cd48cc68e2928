// Checks that a mesh is something every algorithm downstream can trust: indices in range,
// faces of at least 3 distinct vertices, finite coordinates, owner/neighbour consistent,
// every cell closed (each edge of a cell used exactly twice, once in each direction, with
// faces outward for the owner and inward for the neighbour) and of positive volume.
// Each problem is one sentence naming mesh.sourceName, the face, cell or point index and
// what is wrong.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace facetray::mesh {

// Up to maxProblems problems in the order they are found; empty for a valid mesh. A mesh
// whose arrays do not even agree in size stops at that first problem.
std::vector<std::string> findMeshProblems(const Mesh& mesh, size_t maxProblems = 20);

// Throws MeshError with the first problem (and how many more were found).
void validateMesh(const Mesh& mesh);

// One tuple per cell (or point) of `mesh` and every value finite; throws MeshError otherwise.
void validateFieldData(const Mesh& mesh, const FieldData& data);

}  // namespace facetray::mesh
