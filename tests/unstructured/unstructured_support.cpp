#include "unstructured/unstructured_support.h"

#include <bit>
#include <string>

#include "mesh/openfoam/openfoam_reader.h"
#include "volume/ray_face_intersection.h"
#include "volume/ray_setup_reference.h"
#include "volume/unstructured_face_geometry.h"

namespace facetray::unstructured_test {

FrameSetup makeFrame(const scene::Camera& camera, const scene::TransferFunction& transfer, float step,
                     volume::MarchMode mode, uint32_t size, float termination) {
    volume::MarchSettings settings;
    settings.step = step;
    settings.mode = mode;
    settings.termination_transmittance = termination;
    settings.background = glm::vec3(0.1f, 0.15f, 0.2f);
    return makeFrame(camera, transfer, settings, size);
}

FrameSetup makeFrame(const scene::Camera& camera, const scene::TransferFunction& transfer,
                     const volume::MarchSettings& settings, uint32_t size) {
    FrameSetup s;
    s.table = transfer.sampleTable();
    s.frame = volume::makeMarchFrame(camera, transfer, settings, s.table.size(), size, size);
    return s;
}

scene::TransferFunction rampTransfer(float alpha, float unitDistance, float sMin, float sMax) {
    scene::TransferFunction t;
    t.colors = {{0.0f, glm::vec3(0.0f)}, {1.0f, glm::vec3(1.0f)}};
    t.opacity = {{0.0f, alpha}, {1.0f, alpha}};
    t.s_min = sMin;
    t.s_max = sMax;
    t.unit_distance = unitDistance;
    return t;
}

const mesh::Mesh& hotRoomDual() {
    static const mesh::Mesh mesh = mesh::readOpenFoamCase(std::string(FACETRAY_SHARED_DATA_DIR) + "/hotRoomDual");
    return mesh;
}

std::optional<glm::dvec2> boxInterval(const mesh::Bounds& box, const scene::Ray& ray) {
    double t0 = 0.0, t1 = 1e300;
    for (int a = 0; a < 3; ++a) {
        const double o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0) {
            if (o < box.lo[a] || o > box.hi[a]) return std::nullopt;
            continue;
        }
        const double n = (box.lo[a] - o) / d, f = (box.hi[a] - o) / d;
        t0 = std::max(t0, std::min(n, f));
        t1 = std::min(t1, std::max(n, f));
    }
    if (!(t0 < t1)) return std::nullopt;
    return glm::dvec2(t0, t1);
}

volume::UnstructuredBrickView viewOf(const mesh::bricks::Brick& brick, const std::vector<volume::VertexValue>& values,
                                     const volume::UnstructuredSampling& sampling) {
    return volume::brickView(brick, values, sampling);
}

Entry bruteForceEntry(const mesh::bricks::Brick& brick, const scene::Ray& ray, float tMin) {
    const volume::ShearedRay sheared = volume::shearRay(ray.origin, ray.direction);
    Entry best;
    float bestT = 3e38f;
    for (uint32_t entry : brick.boundaryFaces) {
        const uint32_t address = entry & 0xFFFFFFu;
        const uint32_t header = brick.tsfsl.words[address];
        for (uint32_t i = 0; i < volume::faceTriangleCount(header); ++i) {
            const glm::uvec3 tri = volume::faceTriangle(brick.tsfsl.words, address, header, i);
            float t;
            if (volume::intersectAlongNormal(sheared, volume::vertexPosition(brick.tsfsl.vertices, tri.x),
                                             volume::vertexPosition(brick.tsfsl.vertices, tri.y),
                                             volume::vertexPosition(brick.tsfsl.vertices, tri.z), t) &&
                t > tMin && t < bestT) {
                bestT = t;
                best = {volume::entryFaceReference(entry), std::bit_cast<uint32_t>(t)};
            }
        }
    }
    return best;
}

double clippedLength(const std::vector<volume::CellSegment>& segments, double lo, double hi) {
    double sum = 0.0;
    for (const volume::CellSegment& s : segments) sum += std::max(0.0, std::min<double>(s.t1, hi) - std::max<double>(s.t0, lo));
    return sum;
}

}  // namespace facetray::unstructured_test
