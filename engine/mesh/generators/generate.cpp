#include "mesh/generators/generate.h"

#include "mesh/generators/analytic_fields.h"
#include "mesh/generators/generators.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh {

bool isGeneratorSpec(std::string_view source) { return source.starts_with("gen:"); }

Mesh generateMesh(std::string_view text) {
    generators::GeneratorSpec spec(text);
    Mesh mesh;
    if (spec.name() == "hexbox") mesh = generators::generateHexBox(spec);
    else if (spec.name() == "mixed") mesh = generators::generateMixed(spec);
    else if (spec.name() == "poly") mesh = generators::generatePoly(spec);
    else throw MeshError(spec.text() + ": there is no generator '" + spec.name() + "' (known: hexbox, mixed, poly).");
    generators::attachAnalyticFields(mesh);
    return mesh;
}

}  // namespace facetray::mesh
