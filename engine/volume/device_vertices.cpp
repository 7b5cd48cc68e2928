#include "volume/device_vertices.h"

#include <stdexcept>
#include <string>

#include "mesh/tsfsl/traversal.h"
#include "volume/memory_manager.h"

namespace facetray::volume {

namespace {

VertexValue ringMean(std::span<const uint32_t> ring, std::span<const VertexValue> pointValues) {
    VertexValue sum(0.0f);
    for (const uint32_t v : ring) sum += pointValues[v];
    return sum / float(ring.size());
}

}  // namespace

VertexValue fanCentroidValue(std::span<const uint32_t> words, uint32_t address, std::span<const VertexValue> pointValues) {
    return ringMean(mesh::tsfsl::faceGeometry(words, address).ring, pointValues);
}

std::vector<VertexValue> vertexValues(const mesh::tsfsl::PackedTsfsl& tsfsl, std::span<const VertexValue> pointValues) {
    if (pointValues.size() != tsfsl.pointCount)
        throw std::invalid_argument("vertex values: " + std::to_string(pointValues.size()) + " point values for " +
                                    std::to_string(tsfsl.pointCount) + " points");
    std::vector<VertexValue> values(pointValues.begin(), pointValues.end());
    values.resize(tsfsl.vertexCount());
    for (const uint32_t address : tsfsl.faceAddress) {
        const mesh::tsfsl::FaceGeometry face = mesh::tsfsl::faceGeometry(tsfsl.words, address);
        if (face.fan) values[face.centroid] = ringMean(face.ring, pointValues);
    }
    return values;
}

std::vector<glm::vec4> deviceVertices(std::span<const float> positions, std::span<const VertexValue> values) {
    const size_t count = positions.size() / 3;
    if (!values.empty() && values.size() != count)
        throw std::invalid_argument("device vertices: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(count) + " vertices");
    std::vector<glm::vec4> texels(count);
    for (size_t v = 0; v < count; ++v)
        texels[v] = {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], values.empty() ? 0.0f : values[v].x};
    return texels;
}

uint64_t unstructuredDeviceBytes(const mesh::bricks::Brick& brick, SamplingMode mode) {
    const bool cellValues = mode == SamplingMode::Constant;
    return bufferBytes(brick.tsfsl.words.size(), sizeof(uint32_t)) +
           bufferBytes(brick.tsfsl.vertexCount(), sizeof(glm::vec4)) +
           bufferBytes(brick.boundaryFaces.size(), sizeof(uint32_t)) +
           (cellValues ? bufferBytes(brick.globalCells.size(), sizeof(VertexValue))
                       : bufferBytes(brick.tsfsl.vertexCount(), sizeof(float))) +
           bufferBytes(brick.tetrahedronTableBytes() / sizeof(glm::uvec4), sizeof(glm::uvec4));
}

}  // namespace facetray::volume
