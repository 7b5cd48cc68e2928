// Exact cell-plane intersection (thesis §3.2, §4.2.1): the polygons where a plane cuts the
// cells of a mesh, triangulated, with a field's values at their corners. Faces are read as
// the renderer reads them (triangles; quads as two triangles from vertex 0; larger faces as
// the fan around faceCentroid), so the section lies on the same surfaces the rays cross,
// non-planar faces included.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace facetray::mesh {

struct Plane {
    glm::dvec3 origin{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};  // need not be unit length, must not be zero
};

struct SliceGeometry {
    std::vector<glm::vec3> positions;  // three per triangle
    std::vector<float> values;         // per position: the field there
    std::vector<uint32_t> cells;       // per triangle: the cell it cuts
    uint32_t cutCells = 0;             // cells the plane cuts
    uint32_t openSections = 0;         // cut cells whose section did not close (broken cells), left out
    size_t triangleCount() const { return cells.size(); }
};

// The section of every cell the plane cuts. `values` holds one value per cell (location Cell:
// each polygon takes its cell's value) or per point (location Point: linear along the cut
// edges; a fan centroid takes the mean of its face's vertices). A vertex exactly on the plane
// counts as lying on its positive side, so every cut is a proper edge crossing. A non-convex
// cell may give several polygons, and polygons with holes where other cells pass through it.
SliceGeometry sliceMesh(const Mesh& mesh, const Plane& plane, std::span<const float> values, FieldLocation location);

// Triangulates a simple polygon given in 2D (either winding; repeated points, as where a hole
// is bridged in, allowed) by ear clipping: indices into `polygon`, three per triangle, n - 2
// counter-clockwise triangles.
std::vector<uint32_t> triangulatePolygon(std::span<const glm::dvec2> polygon);

}  // namespace facetray::mesh
