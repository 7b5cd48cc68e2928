// Smooth analytic fields for generated meshes, computed from the mesh geometry when loaded.
//
// With u the position normalised to the mesh bounds ([0,1]^3) and t the time step (0..3):
//   temperature (point)  300 + 10 exp(-|u - c(t)|^2 / 0.08) + 2 u_y, a warm blob moving on a
//                        circle c(t) = (0.5 + 0.25 cos(pi t / 2), 0.3 + 0.1 t, 0.5 + 0.25 sin(pi t / 2))
//   pressure (cell)      1e5 + 50 (1 - u_y) + 5 sin(2 pi (u_x + 0.1 t)) cos(2 pi u_z), at cell centroids
//   velocity (cell)      (1 + 0.25 t) (0.5 - u_z, 0.2 sin(pi u_x), u_x - 0.5), a swirl about the y axis
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace facetray::mesh::generators {

// Sets mesh.fields: the three fields above over time steps "0" .. "3".
void attachAnalyticFields(Mesh& mesh);

double analyticTemperature(const glm::dvec3& u, double t);
double analyticPressure(const glm::dvec3& u, double t);
glm::dvec3 analyticVelocity(const glm::dvec3& u, double t);

}  // namespace facetray::mesh::generators
