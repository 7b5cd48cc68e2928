// Face and cell geometry of general polyhedra with non-planar faces.
//
// A face is read as a fan of triangles around its centroid; a cell as the tetrahedra
// spanned by those triangles and an estimate of the cell centre. The volume so obtained
// is exact for the piecewise-linear surface the fan describes, so the volumes of all
// cells add up to the volume the boundary fans enclose. Renderers that fan faces should
// use faceCentroid() as the fan point to see the same surface.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace facetray::mesh {

// Mean of the face's vertices: the apex of the provisional fan that defines faceCentroid.
glm::dvec3 faceVertexAverage(const Mesh& mesh, uint32_t face);

struct FaceGeometry {
    glm::dvec3 centroid{0.0};    // area-weighted centroid of the fan triangles (OpenFOAM's face centre)
    glm::dvec3 areaVector{0.0};  // sum of the fan triangles' area vectors; points out of the owner
};

// OpenFOAM's construction: triangles around the vertex average give the centroid (weighted by
// triangle area) and the area vector (sum). Triangles are used as they are.
FaceGeometry faceGeometry(const Mesh& mesh, uint32_t face);
glm::dvec3 faceCentroid(const Mesh& mesh, uint32_t face);
glm::dvec3 faceAreaVector(const Mesh& mesh, uint32_t face);

struct CellGeometry {
    std::vector<glm::dvec3> centroids;  // volume-weighted centroid of each cell
    std::vector<double> volumes;        // positive for a cell whose faces point outward
};

// All cells at once (each face is visited once and contributes to both of its cells).
CellGeometry computeCellGeometry(const Mesh& mesh);
std::vector<double> cellVolumes(const Mesh& mesh);
std::vector<glm::dvec3> cellCentres(const Mesh& mesh);

}  // namespace facetray::mesh
