// A brick's vertices as the traversal reads them on the device (docs/tsfsl-layout.md, "On the
// device"): one 16-byte texel per vertex holding the host array's x, y, z and, in w, the
// scalar the traversal interpolates there, so that one fetch gives a vertex its position and
// its value. The vertex's degree of interest lies in a 4-byte texel of its own, and bricks
// sampled with cell values (SamplingMode::Constant) keep w at 0 and an 8-byte (scalar, DOI)
// texel per cell. Fan centroids, which have no point value, take the mean of their ring's
// values: fanCentroidValue, which the C++ reference computes where it meets a centroid.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/bricks/bricked_mesh.h"
#include "mesh/tsfsl/packed.h"
#include "volume/unstructured_mean_value.h"
#include "volume/unstructured_params.h"

namespace facetray::volume {

// The value at the centroid of the fan face at `address`: the mean of its ring's point values,
// summed in ring order.
VertexValue fanCentroidValue(std::span<const uint32_t> words, uint32_t address, std::span<const VertexValue> pointValues);

// The value of every vertex of the array: the point values, then each fan centroid's
// fanCentroidValue. Throws std::invalid_argument unless there is one point value per point.
std::vector<VertexValue> vertexValues(const mesh::tsfsl::PackedTsfsl& tsfsl, std::span<const VertexValue> pointValues);

// The texels of the vertex array `positions` (x, y, z per vertex): w is values[v].x, or 0
// where values is empty. Throws std::invalid_argument unless values is empty or has one
// value per vertex.
std::vector<glm::vec4> deviceVertices(std::span<const float> positions, std::span<const VertexValue> values);

// The bytes a brick holds on the device when sampled in `mode`: TSFSL words, vertex texels,
// boundary entries, the DOI per vertex (point values) or (scalar, DOI) per cell, and the
// neighbour table of a brick of tetrahedra (one texel for other bricks).
uint64_t unstructuredDeviceBytes(const mesh::bricks::Brick& brick, SamplingMode mode);

}  // namespace facetray::volume
