// The mesh boundary as a binary glTF (.glb) that any glTF viewer opens: boundary faces
// triangulated the way the renderer sees them (quads split in two, larger faces fanned
// around their centroid), with a scalar field mapped to a vertex colour (COLOR_0).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "mesh/fields.h"
#include "mesh/mesh.h"

namespace facetray::io {

struct BoundaryExportSummary {
    uint64_t triangles = 0;
    uint64_t vertices = 0;
    float valueMin = 0.0f;  // the range mapped onto the colour map (0 and 0 without values)
    float valueMax = 0.0f;
};

// values: one scalar per point or per cell, or null for a plain grey surface. location says
// which; left out, it follows from the length (an error when points and cells are as many).
// Point values are interpolated over each face; cell values colour each face flat. Colours
// follow ParaView's "Cool to Warm" map over the finite range of the values.
// Throws std::runtime_error naming the path when the values do not fit or writing fails.
BoundaryExportSummary exportBoundaryGlb(const mesh::Mesh& mesh, const std::vector<float>* values,
                                        const std::filesystem::path& path,
                                        std::optional<mesh::FieldLocation> location = std::nullopt);

}  // namespace facetray::io
