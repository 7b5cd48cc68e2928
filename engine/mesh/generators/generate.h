// Meshes made from a spec string, deterministic for a given spec:
//
//   gen:NAME                       defaults
//   gen:NAME?key=value&key=value   parameters (unknown keys are an error)
//
// gen:hexbox   perturbed hexahedral box
//   nx, ny, nz      cells per axis (default 16, 16, 16)
//   perturbation    interior point jitter as a fraction of the spacing, 0..0.4 (default 0.2)
//   seed            random seed (default 1)
//   sx, sy, sz      box size (default 1, 1, 1)
// gen:mixed    tetrahedra, prisms, pyramids and hexahedra split from a perturbed hex box:
//              x < 1/4: hexahedra; 1/4..1/2: each hex split into 6 pyramids around its centre
//              (a pyramid whose base touches triangles is split into 2 tetrahedra); x > 1/2:
//              2 prisms per hex for z < 1/2, 6 tetrahedra per hex above. Faces stay conforming.
//   nx, ny, nz, perturbation (at most 0.2), seed, sx, sy, sz   as for hexbox (default 12, 12, 12, 0.2, 1)
// gen:poly     general polyhedra: agglomerates of neighbouring cells of a fine perturbed hex
//              grid (non-convex, ~18 faces per cell at fine=8); the fine faces between two
//              agglomerates are merged into non-planar polygons: each polygon is a disk of fine
//              faces grown as far as it stays nearly flat (at most one right-angled fold) and
//              its fan around the centroid does not fold over. Topology passes checkMesh; the
//              cells are far from convex (checkMesh's geometric quality checks fail, on purpose).
//   cells           target cell count (default 20000; the result is within a few percent)
//   fine            fine hex cells per polyhedron (default 8, 2..64)
//   max_face_vertices  largest merged face (default 32, 4..60); larger patches stay split
//   perturbation    fine point jitter (default 0.25), seed (default 1), sx, sy, sz (default 1)
//
// Every generated mesh carries analytic fields over time steps "0" "1" "2" "3", computed when
// loaded: "temperature" (point scalar), "pressure" (cell scalar), "velocity" (cell vector).
// Box faces are planar; hexbox and poly name them as patches xmin, xmax, ymin, ymax, zmin, zmax.
#pragma once

#include <string_view>

#include "mesh/mesh.h"

namespace facetray::mesh {

// Throws MeshError naming the spec for unknown generators, keys or out-of-range values.
Mesh generateMesh(std::string_view spec);

// Whether `source` names a generator ("gen:...").
bool isGeneratorSpec(std::string_view source);

}  // namespace facetray::mesh
