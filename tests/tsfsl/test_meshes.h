// Small hand-built meshes for the TSFSL and brick tests, with orientation controls that make
// the face sequence generation work hard (many cells facing nothing after the first phase).
#pragma once

#include <cstdint>
#include <array>
#include <functional>
#include <vector>

#include "mesh/mesh.h"

namespace facetray::tsfsl_test {

// nx*ny*nz hexahedra on a unit-spaced grid; vertices jittered by up to `jitter` (seeded).
mesh::Mesh hexBlock(uint32_t nx, uint32_t ny, uint32_t nz, double jitter = 0.0, uint32_t seed = 1);

// The same grid split into six tetrahedra per cube (Freudenthal), faces matched.
mesh::Mesh tetBlock(uint32_t nx, uint32_t ny, uint32_t nz, double jitter = 0.0, uint32_t seed = 1);

// Cells given as tetrahedra (4 point ids each): faces matched, oriented outward.
mesh::Mesh meshFromTets(std::vector<glm::dvec3> points, const std::vector<std::array<uint32_t, 4>>& tets);

// A stack of `layers` n-gonal prisms: the n-gon faces (shared between layers) are non-planar.
mesh::Mesh prismStack(uint32_t sides, uint32_t layers);

// Merges cells: cell c becomes group[c]; faces between cells of one group disappear, so the
// groups become (typically non-convex) polyhedra.
mesh::Mesh agglomerate(const mesh::Mesh& mesh, const std::vector<uint32_t>& group);

// Turns every interior face for which `flip(face)` holds around (owner and neighbour swapped,
// vertex order reversed), which keeps the mesh valid but changes which cell it faces.
void flipFaces(mesh::Mesh& mesh, const std::function<bool(uint32_t face)>& flip);

// Mean of the cell's face vertices (a cheap interior point of a convex cell).
std::vector<glm::dvec3> cellVertexAverages(const mesh::Mesh& mesh);

}  // namespace facetray::tsfsl_test
