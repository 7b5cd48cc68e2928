// Checks every test runs on a TSFSL built from a mesh: the properties §2.4.1.2 promises and
// the traversal results against the mesh model's own cell-to-face lists.
#pragma once

#include "mesh/mesh.h"
#include "mesh/tsfsl/face_sequences.h"
#include "mesh/tsfsl/packed.h"

namespace facetray::tsfsl_test {

// Number of links the array stores: back links that lead somewhere plus one front link per
// terminator, found by scanning the array record by record.
uint64_t countStoredLinks(const mesh::tsfsl::PackedTsfsl& packed);

// Adds GoogleTest failures for every violated property.
void expectConsistentTsfsl(const mesh::Mesh& mesh, const mesh::tsfsl::FaceSequences& sequences,
                           const mesh::tsfsl::PackedTsfsl& packed);

}  // namespace facetray::tsfsl_test
