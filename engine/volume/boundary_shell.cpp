#include "volume/boundary_shell.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "mesh/tsfsl/layout.h"
#include "volume/ray_setup_reference.h"
#include "volume/memory_manager.h"

namespace facetray::volume {

namespace tsfsl = mesh::tsfsl;

namespace {

// The face record at `address`: its data words (vertex indices, or for a fan the centroid,
// the radius bits and the ring).
std::vector<uint32_t> faceData(const mesh::bricks::Brick& brick, uint32_t address) {
    const std::vector<uint32_t>& words = brick.tsfsl.words;
    if (address >= words.size() || tsfsl::afterFace(address, words[address]) > words.size())
        throw std::runtime_error("brick boundary entry names face address " + std::to_string(address) +
                                 " outside its " + std::to_string(words.size()) + " words");
    const uint32_t header = words[address];
    return {words.begin() + address + 1, words.begin() + tsfsl::afterFace(address, header)};
}

// Indices of the vertex words of a record (the radius word of a fan is not one).
bool isVertexWord(size_t i, bool fan) { return !(fan && i == 1); }

}  // namespace

uint64_t shellBytes(uint64_t words, uint64_t faces, uint64_t vertices) {
    return bufferBytes(words, sizeof(uint32_t)) + 2 * bufferBytes(faces, sizeof(uint32_t)) +
           bufferBytes(vertices, sizeof(glm::vec4));  // device_vertices.h
}

BoundaryShell makeBoundaryShell(const mesh::bricks::Brick& brick) {
    BoundaryShell shell;
    mesh::bricks::Brick& entry = shell.entry;
    entry.box = brick.box;
    entry.maxCellDiameter = brick.maxCellDiameter;
    std::vector<uint32_t>& words = entry.tsfsl.words;
    std::vector<float>& vertices = entry.tsfsl.vertices;
    std::unordered_map<uint32_t, uint32_t> local;  // brick vertex -> shell vertex
    for (uint32_t boundaryEntry : brick.boundaryFaces) {
        const uint32_t address = tsfsl::linkOf(boundaryEntry);
        std::vector<uint32_t> data = faceData(brick, address);
        const bool fan = tsfsl::isFan(brick.tsfsl.words[address]);
        for (size_t i = 0; i < data.size(); ++i) {
            if (!isVertexWord(i, fan)) continue;
            const uint32_t v = data[i];
            if (3 * size_t(v) + 2 >= brick.tsfsl.vertices.size())
                throw std::runtime_error("brick face at address " + std::to_string(address) + " names vertex " +
                                         std::to_string(v) + " outside its vertex array");
            auto [it, added] = local.try_emplace(v, uint32_t(vertices.size() / 3));
            if (added) vertices.insert(vertices.end(), brick.tsfsl.vertices.begin() + 3 * v, brick.tsfsl.vertices.begin() + 3 * v + 3);
            data[i] = it->second;
        }
        entry.boundaryFaces.push_back(
            tsfsl::encodeBoundaryEntry(uint32_t(words.size()), true, tsfsl::onMeshBoundary(boundaryEntry)));
        words.push_back(tsfsl::encodeHeader(tsfsl::kNoLink, uint32_t(data.size()), false, true));
        words.insert(words.end(), data.begin(), data.end());
    }
    entry.tsfsl.pointCount = uint32_t(vertices.size() / 3);
    shell.exit = entry;
    for (uint32_t& e : shell.exit.boundaryFaces) e |= kBoundaryEntryTurnedAroundBit;
    return shell;
}

uint64_t BoundaryShell::bytes() const {
    return shellBytes(entry.tsfsl.words.size(), entry.boundaryFaces.size(), entry.tsfsl.pointCount);
}

uint64_t boundaryShellBytes(const mesh::bricks::Brick& brick) {
    std::unordered_map<uint32_t, bool> vertices;
    uint64_t words = 0;
    for (uint32_t entry : brick.boundaryFaces) {
        const std::vector<uint32_t> data = faceData(brick, tsfsl::linkOf(entry));
        const bool fan = tsfsl::isFan(brick.tsfsl.words[tsfsl::linkOf(entry)]);
        words += 1 + data.size();
        for (size_t i = 0; i < data.size(); ++i)
            if (isVertexWord(i, fan)) vertices.emplace(data[i], true);
    }
    return shellBytes(words, brick.boundaryFaces.size(), vertices.size());
}

}  // namespace facetray::volume
