#include "io/gltf_import.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

namespace facetray::io {
namespace {

constexpr int kTriangles = 4, kTriangleStrip = 5, kTriangleFan = 6;

class Importer {
public:
    Importer(const tinygltf::Model& model, std::string file) : model_(model), file_(std::move(file)) {}

    void node(int index, const glm::dmat4& parent, int depth) {
        if (index < 0 || size_t(index) >= model_.nodes.size()) fail("node " + std::to_string(index) + " does not exist");
        if (depth > 256) fail("nodes nest deeper than 256 levels (a cycle?)");
        const tinygltf::Node& n = model_.nodes[index];
        const glm::dmat4 transform = parent * localTransform(n);
        if (n.mesh >= 0) mesh(n.mesh, transform);
        for (int child : n.children) node(child, transform, depth + 1);
    }

    GltfTriangles result;

private:
    [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(file_ + ": " + what); }

    static glm::dmat4 localTransform(const tinygltf::Node& n) {
        if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());  // column-major, as glTF stores it
        glm::dmat4 m(1.0);
        if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
        if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
        if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
        return m;
    }

    // The bytes of element i of an accessor, checked against its buffer.
    const unsigned char* element(const tinygltf::Accessor& accessor, size_t i, size_t elementSize,
                                 const std::string& where) const {
        if (accessor.sparse.isSparse) fail(where + ": sparse accessors are not supported");
        if (accessor.bufferView < 0 || size_t(accessor.bufferView) >= model_.bufferViews.size())
            fail(where + ": accessor without a buffer view");
        const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
        if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size()) fail(where + ": buffer view without a buffer");
        const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
        const size_t stride = view.byteStride ? view.byteStride : elementSize;
        const size_t offset = view.byteOffset + accessor.byteOffset + i * stride;
        if (offset + elementSize > data.size() || accessor.byteOffset + i * stride + elementSize > view.byteLength)
            fail(where + ": accessor reaches past its buffer");
        return data.data() + offset;
    }

    glm::vec3 position(const tinygltf::Accessor& accessor, size_t i, const std::string& where) const {
        float p[3];
        std::memcpy(p, element(accessor, i, sizeof(p), where), sizeof(p));
        return {p[0], p[1], p[2]};
    }

    uint32_t index(const tinygltf::Accessor& accessor, size_t i, const std::string& where) const {
        switch (accessor.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *element(accessor, i, 1, where);
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t v;
                std::memcpy(&v, element(accessor, i, 2, where), 2);
                return v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                uint32_t v;
                std::memcpy(&v, element(accessor, i, 4, where), 4);
                return v;
            }
        }
        fail(where + ": indices must be unsigned bytes, shorts or ints");
    }

    void mesh(int meshIndex, const glm::dmat4& transform) {
        if (meshIndex < 0 || size_t(meshIndex) >= model_.meshes.size()) fail("mesh " + std::to_string(meshIndex) + " does not exist");
        const tinygltf::Mesh& m = model_.meshes[meshIndex];
        for (size_t p = 0; p < m.primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = m.primitives[p];
            const std::string where = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p);
            if (primitive.mode != kTriangles && primitive.mode != kTriangleStrip && primitive.mode != kTriangleFan) continue;
            const auto found = primitive.attributes.find("POSITION");
            if (found == primitive.attributes.end()) fail(where + ": no POSITION attribute");
            if (found->second < 0 || size_t(found->second) >= model_.accessors.size()) fail(where + ": bad POSITION accessor");
            const tinygltf::Accessor& positions = model_.accessors[found->second];
            if (positions.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || positions.type != TINYGLTF_TYPE_VEC3)
                fail(where + ": POSITION must be float vec3");
            std::vector<uint32_t> corners;
            if (primitive.indices >= 0) {
                if (size_t(primitive.indices) >= model_.accessors.size()) fail(where + ": bad index accessor");
                const tinygltf::Accessor& indices = model_.accessors[primitive.indices];
                for (size_t i = 0; i < indices.count; ++i) corners.push_back(index(indices, i, where));
            } else {
                for (size_t i = 0; i < positions.count; ++i) corners.push_back(uint32_t(i));
            }
            glm::vec4 color(1.0f);
            if (primitive.material >= 0 && size_t(primitive.material) < model_.materials.size()) {
                const std::vector<double>& f = model_.materials[primitive.material].pbrMetallicRoughness.baseColorFactor;
                if (f.size() == 4) color = glm::vec4(f[0], f[1], f[2], f[3]);
            }
            auto triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
                for (uint32_t v : {a, b, c}) {
                    if (v >= positions.count) fail(where + ": index " + std::to_string(v) + " past its " +
                                                   std::to_string(positions.count) + " positions");
                    result.positions.emplace_back(transform * glm::dvec4(position(positions, v, where), 1.0));
                }
                result.colors.push_back(color);
            };
            const size_t n = corners.size();
            if (primitive.mode == kTriangles)
                for (size_t i = 0; i + 2 < n; i += 3) triangle(corners[i], corners[i + 1], corners[i + 2]);
            else if (primitive.mode == kTriangleStrip)
                for (size_t i = 0; i + 2 < n; ++i)
                    i % 2 == 0 ? triangle(corners[i], corners[i + 1], corners[i + 2])
                               : triangle(corners[i + 1], corners[i], corners[i + 2]);
            else
                for (size_t i = 1; i + 1 < n; ++i) triangle(corners[0], corners[i], corners[i + 1]);
        }
    }

    const tinygltf::Model& model_;
    std::string file_;
};

}  // namespace

GltfTriangles importGltfTriangles(const std::filesystem::path& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error, warning;
    const bool binary = path.extension() == ".glb";
    const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, path.string())
                               : loader.LoadASCIIFromFile(&model, &error, &warning, path.string());
    if (!loaded) throw std::runtime_error(path.string() + ": cannot read the glTF file (" + (error.empty() ? warning : error) + ")");
    Importer importer(model, path.string());
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (size_t(scene) >= model.scenes.size()) throw std::runtime_error(path.string() + ": the default scene does not exist");
        roots = model.scenes[scene].nodes;
    } else {
        for (size_t n = 0; n < model.nodes.size(); ++n) roots.push_back(int(n));  // no scene: every node as a root
    }
    for (int root : roots) importer.node(root, glm::dmat4(1.0), 0);
    return std::move(importer.result);
}

}  // namespace facetray::io
