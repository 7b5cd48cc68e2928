// The error every reader, generator and validator throws for bad input: one sentence that
// names the file (or generator spec), the line, face, cell or index, and what is wrong.
#pragma once

#include <stdexcept>

namespace facetray::mesh {

class MeshError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace facetray::mesh
