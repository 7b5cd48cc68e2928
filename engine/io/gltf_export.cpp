#include "io/gltf_export.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <tiny_gltf.h>

#include "io/atomic_file.h"
#include "mesh/geometry.h"

namespace facetray::io {
namespace {

// ParaView's "Cool to Warm" end and middle points, linear in RGB between them.
glm::vec3 coolToWarm(float t) {
    const glm::vec3 cool(0.23f, 0.299f, 0.754f), middle(0.865f, 0.865f, 0.865f), warm(0.706f, 0.016f, 0.150f);
    t = std::clamp(t, 0.0f, 1.0f);
    return t < 0.5f ? glm::mix(cool, middle, 2.0f * t) : glm::mix(middle, warm, 2.0f * t - 1.0f);
}

struct Surface {
    std::vector<glm::vec3> positions;
    std::vector<float> values;
    std::vector<uint32_t> indices;
};

mesh::FieldLocation locationOf(const mesh::Mesh& m, const std::vector<float>& values,
                               std::optional<mesh::FieldLocation> location, const std::filesystem::path& path) {
    const size_t points = m.points.size(), cells = m.cellCount;
    auto fail = [&](const std::string& why) { throw std::runtime_error(path.string() + ": " + why); };
    if (location == mesh::FieldLocation::Point && values.size() != points)
        fail(std::to_string(values.size()) + " point values given for " + std::to_string(points) + " points.");
    if (location == mesh::FieldLocation::Cell && values.size() != cells)
        fail(std::to_string(values.size()) + " cell values given for " + std::to_string(cells) + " cells.");
    if (location) return *location;
    if (points == cells && values.size() == points)
        fail("the mesh has as many points as cells, so say whether the values are point or cell values.");
    if (values.size() == points) return mesh::FieldLocation::Point;
    if (values.size() == cells) return mesh::FieldLocation::Cell;
    fail(std::to_string(values.size()) + " values fit neither the " + std::to_string(points) + " points nor the " +
         std::to_string(cells) + " cells.");
    return mesh::FieldLocation::Cell;
}

// Every boundary face gets its own vertices, so cell values can colour faces flat.
Surface triangulateBoundary(const mesh::Mesh& m, const std::vector<float>* values, mesh::FieldLocation location) {
    Surface s;
    const bool perPoint = values && location == mesh::FieldLocation::Point;
    for (uint32_t f = 0; f < m.faceCount(); ++f) {
        if (!m.isBoundaryFace(f)) continue;
        const uint32_t n = m.faceSize(f);
        const uint32_t base = static_cast<uint32_t>(s.positions.size());
        const float cellValue = values && !perPoint ? (*values)[m.owner[f]] : 0.0f;
        float ringSum = 0.0f;
        for (const uint32_t* v = m.faceBegin(f); v != m.faceBegin(f) + n; ++v) {
            s.positions.emplace_back(m.points[*v]);
            const float value = perPoint ? (*values)[*v] : cellValue;
            s.values.push_back(value);
            ringSum += value;
        }
        if (n <= 4) {
            for (uint32_t i = 1; i + 1 < n; ++i) s.indices.insert(s.indices.end(), {base, base + i, base + i + 1});
            continue;
        }
        // The renderer's fan around the face centroid, so the exported surface is the rendered one.
        const uint32_t centre = static_cast<uint32_t>(s.positions.size());
        s.positions.emplace_back(mesh::faceCentroid(m, f));
        s.values.push_back(perPoint ? ringSum / static_cast<float>(n) : cellValue);
        for (uint32_t i = 0; i < n; ++i) s.indices.insert(s.indices.end(), {centre, base + i, base + (i + 1) % n});
    }
    return s;
}

template <class T>
uint32_t appendView(tinygltf::Model& model, const std::vector<T>& data, int target) {
    std::vector<unsigned char>& bytes = model.buffers[0].data;
    const size_t offset = bytes.size();
    bytes.resize(offset + data.size() * sizeof(T));
    std::memcpy(bytes.data() + offset, data.data(), data.size() * sizeof(T));
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = data.size() * sizeof(T);
    view.target = target;
    model.bufferViews.push_back(view);
    return static_cast<uint32_t>(model.bufferViews.size() - 1);
}

int appendAccessor(tinygltf::Model& model, uint32_t view, int componentType, int type, size_t count) {
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(view);
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

}  // namespace

BoundaryExportSummary exportBoundaryGlb(const mesh::Mesh& m, const std::vector<float>* values,
                                        const std::filesystem::path& path,
                                        std::optional<mesh::FieldLocation> location) {
    const mesh::FieldLocation where = values ? locationOf(m, *values, location, path) : mesh::FieldLocation::Point;
    const Surface s = triangulateBoundary(m, values, where);
    if (s.indices.empty()) throw std::runtime_error(path.string() + ": the mesh has no boundary faces to export.");

    BoundaryExportSummary summary;
    summary.triangles = s.indices.size() / 3;
    summary.vertices = s.positions.size();
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (float v : s.values)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (values && lo <= hi) summary.valueMin = lo, summary.valueMax = hi;

    std::vector<glm::vec3> colours;
    colours.reserve(s.values.size());
    for (float v : s.values) {
        if (!values) {
            colours.emplace_back(0.8f);
        } else if (!std::isfinite(v)) {
            colours.emplace_back(0.5f);  // missing data: mid grey
        } else {
            colours.push_back(coolToWarm(hi > lo ? (v - lo) / (hi - lo) : 0.5f));
        }
    }

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "facetray";
    model.buffers.emplace_back();
    const uint32_t positionView = appendView(model, s.positions, TINYGLTF_TARGET_ARRAY_BUFFER);
    const uint32_t colourView = appendView(model, colours, TINYGLTF_TARGET_ARRAY_BUFFER);
    const uint32_t indexView = appendView(model, s.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

    const int position =
        appendAccessor(model, positionView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, s.positions.size());
    glm::vec3 boxLo(std::numeric_limits<float>::max()), boxHi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : s.positions) boxLo = glm::min(boxLo, p), boxHi = glm::max(boxHi, p);
    model.accessors[position].minValues = {boxLo.x, boxLo.y, boxLo.z};
    model.accessors[position].maxValues = {boxHi.x, boxHi.y, boxHi.z};
    const int colour =
        appendAccessor(model, colourView, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, colours.size());
    const int index =
        appendAccessor(model, indexView, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, s.indices.size());

    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = position;
    primitive.attributes["COLOR_0"] = colour;
    primitive.indices = index;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh gltfMesh;
    gltfMesh.name = m.sourceName.empty() ? "boundary" : m.sourceName;
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    writeAtomically(path, [&](const std::filesystem::path& temporary) {
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToFile(&model, temporary.string(), true, true, false, true))
            throw std::runtime_error(path.string() + ": the glTF file could not be written.");
    });
    return summary;
}

}  // namespace facetray::io
