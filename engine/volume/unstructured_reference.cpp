#include "volume/unstructured_reference.h"

#include <bit>
#include <limits>
#include <optional>
#include <string>

#include "volume/ray_setup_reference.h"
#include "volume/unstructured_traversal.h"

namespace facetray::volume {

BrickValues gatherBrickValues(const mesh::bricks::Brick& brick, std::span<const float> field,
                              mesh::FieldLocation location, std::span<const float> doi) {
    const bool cells = location == mesh::FieldLocation::Cell;
    const std::vector<uint32_t>& global = cells ? brick.globalCells : brick.globalPoints;
    const size_t count = cells ? global.size() : brick.tsfsl.pointCount;
    if (!doi.empty() && doi.size() != field.size())
        throw std::invalid_argument("a DOI of " + std::to_string(doi.size()) + " values for a field of " +
                                    std::to_string(field.size()));
    BrickValues values(count);
    for (size_t i = 0; i < count; ++i) {
        if (global[i] >= field.size())
            throw std::invalid_argument(std::string(cells ? "cell" : "point") + " field of " +
                                        std::to_string(field.size()) + " values has no value for mesh index " +
                                        std::to_string(global[i]));
        values[i] = VertexValue(field[global[i]], doi.empty() ? 1.0f : doi[global[i]]);
    }
    return values;
}

std::vector<BrickValues> gatherBrickValues(const mesh::bricks::BrickedMesh& bricked, std::span<const float> field,
                                           mesh::FieldLocation location, std::span<const float> doi) {
    std::vector<BrickValues> values;
    for (const mesh::bricks::Brick& brick : bricked.bricks) values.push_back(gatherBrickValues(brick, field, location, doi));
    return values;
}

std::vector<uint32_t> brickOrder(const mesh::bricks::KdTree& tree, const scene::PackedCamera& camera) {
    if (camera.eye.w != 0.0f) return tree.frontToBack(glm::dvec3(glm::vec3(camera.forward)));
    return tree.frontToBackFromEye(glm::dvec3(glm::vec3(camera.eye)));
}

void checkExitDepths(std::span<const uint32_t> exitDepth, uint32_t width, uint32_t brick, uint32_t layer) {
    for (size_t i = 0; i < exitDepth.size(); ++i) {
        if (!isTraversalFailure(exitDepth[i])) continue;
        throw TraversalError("brick " + std::to_string(brick) + ", depth layer " + std::to_string(layer) + ", pixel (" +
                             std::to_string(i % width) + ", " + std::to_string(i / width) + "): " +
                             (exitDepth[i] == kStepLimitExceeded ? "the traversal exceeded its step limit (a corrupt TSFSL array)"
                              : exitDepth[i] == kLoopCut         ? "the GPU driver cut the traversal's loops short"
                                                                 : "the ray found no exit face from a cell it is in"));
    }
}

namespace {

// The rays of the pixels that a depth layer set up from tMin would start.
uint32_t raysStartingLayer(const mesh::bricks::Brick& brick, const UnstructuredBrickParams& params,
                           const MarchFrame& frame, std::span<const float> tMin, std::span<const glm::vec2> intervals) {
    const uint32_t width = frame.mode_table_size.z, height = frame.mode_table_size.w;
    const RaySetupLayer setup = referenceRaySetup(brick, frame.camera, width, height, tMin, walkToBox(params));
    uint32_t rays = 0;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t i = size_t(y) * width + x;
            float tb0, tb1;
            rays += startsLayer(params, scene::packedCameraRay(frame.camera, x, y), setup.entryFace[i],
                                std::bit_cast<uint32_t>(setup.entryT[i]), intervals.empty() ? kWholeRay : intervals[i],
                                tb0, tb1);
        }
    return rays;
}

}  // namespace

BrickReferenceLayers renderUnstructuredBrickReference(const mesh::bricks::Brick& brick, uint32_t index,
                                                      const BrickValues& values, const UnstructuredSampling& sampling,
                                                      const MarchFrame& frame, std::span<const glm::vec4> table,
                                                      uint32_t maxLayers, AccumulationImage& accumulation,
                                                      unsigned threads, std::span<const glm::vec2> intervals) {
    const uint32_t width = frame.mode_table_size.z, height = frame.mode_table_size.w;
    const size_t pixels = size_t(width) * height;
    const bool mip = frame.mode_table_size.x == uint32_t(MarchMode::MaximumIntensity);
    const bool constant = sampling.mode == SamplingMode::Constant;
    const size_t expected = constant ? brick.globalCells.size() : brick.tsfsl.pointCount;
    if (values.size() != expected)
        throw std::invalid_argument("brick " + std::to_string(index) + " has " + std::to_string(values.size()) +
                                    " values, its " + (constant ? "cells" : "points") + " need " +
                                    std::to_string(expected));
    const UnstructuredBrickView view = brickView(brick, values, sampling);
    std::vector<float> tMin(pixels);
    std::vector<uint32_t> entryDepth(pixels), exitDepth;
    // Layer 0 starts at t = 0; terminated rays skip the brick.
    for (size_t i = 0; i < pixels; ++i)
        tMin[i] = !mip && 1.0f - accumulation.pixels[i].a < frame.background_and_termination.w
                      ? std::numeric_limits<float>::infinity()
                      : 0.0f;
    uint32_t layers = 0;
    bool more = true;
    for (uint32_t layer = 0; layer < maxLayers && more; ++layer) {
        const RaySetupLayer setup =
            referenceRaySetup(brick, frame.camera, width, height, tMin, walkToBox(view.params));
        for (size_t i = 0; i < pixels; ++i) entryDepth[i] = std::bit_cast<uint32_t>(setup.entryT[i]);
        const std::optional<TraversalFailure> failure =
            traverseLayer(frame, table, view, setup.entryFace, entryDepth, accumulation, exitDepth, threads, intervals);
        ++layers;
        if (failure)
            throw TraversalError("the traversal of brick " + std::to_string(index) + ", depth layer " +
                                 std::to_string(layer) + " failed at " + describe(*failure));
        more = false;
        for (size_t i = 0; i < pixels; ++i) {
            const bool next = exitDepth[i] != kNoFurtherLayer;
            tMin[i] = next ? std::bit_cast<float>(exitDepth[i]) : std::numeric_limits<float>::infinity();
            more = more || next;
        }
    }
    return {layers, more ? raysStartingLayer(brick, view.params, frame, tMin, intervals) : 0u};
}

UnstructuredReferenceResult renderUnstructuredReference(const mesh::bricks::BrickedMesh& bricked,
                                                        const std::vector<BrickValues>& brickValues,
                                                        const MarchFrame& frame, std::span<const glm::vec4> table,
                                                        const UnstructuredSampling& sampling, uint32_t maxLayers,
                                                        unsigned threads) {
    return renderUnstructuredReference(bricked, brickValues, frame, table,
                                       std::vector<UnstructuredSampling>(bricked.bricks.size(), sampling), maxLayers,
                                       threads);
}

UnstructuredReferenceResult renderUnstructuredReference(const mesh::bricks::BrickedMesh& bricked,
                                                        const std::vector<BrickValues>& brickValues,
                                                        const MarchFrame& frame, std::span<const glm::vec4> table,
                                                        const std::vector<UnstructuredSampling>& sampling,
                                                        uint32_t maxLayers, unsigned threads,
                                                        std::span<const SurfaceLayer> surfaces) {
    if (brickValues.size() != bricked.bricks.size() || sampling.size() != bricked.bricks.size())
        throw std::invalid_argument("renderUnstructuredReference needs one value array and sampling per brick (" +
                                    std::to_string(bricked.bricks.size()) + "), got " +
                                    std::to_string(brickValues.size()) + " and " + std::to_string(sampling.size()));
    const uint32_t width = frame.mode_table_size.z, height = frame.mode_table_size.w;
    const size_t pixels = size_t(width) * height;
    UnstructuredReferenceResult result{AccumulationImage(width, height), {}, 0, 0};
    // The volume in front of each surface layer, that layer, and the volume behind the last.
    for (size_t segment = 0; segment <= surfaces.size(); ++segment) {
        const std::vector<glm::vec2> intervals =
            surfaces.empty() ? std::vector<glm::vec2>{} : rayIntervals(surfaces, segment, pixels);
        for (uint32_t b : brickOrder(bricked.tree, frame.camera)) {
            const BrickReferenceLayers ran = renderUnstructuredBrickReference(
                bricked.bricks[b], b, brickValues[b], sampling[b], frame, table, maxLayers, result.accumulation, threads,
                intervals);
            result.layers += ran.layers;
            result.raysPastLastLayer += ran.raysPastLastLayer;
        }
        if (segment < surfaces.size()) compositeSurfaceLayer(result.accumulation, surfaces[segment]);
    }
    result.image = finishImage(frame, table, result.accumulation);
    return result;
}

}  // namespace facetray::volume
