// The individual generators behind generateMesh (see generate.h for their parameters).
// Each reads its parameters from the spec and returns the mesh without fields.
#pragma once

#include "mesh/generators/generator_spec.h"
#include "mesh/mesh.h"

namespace facetray::mesh::generators {

Mesh generateHexBox(GeneratorSpec& spec);
Mesh generateMixed(GeneratorSpec& spec);
Mesh generatePoly(GeneratorSpec& spec);

}  // namespace facetray::mesh::generators
