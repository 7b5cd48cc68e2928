#include "volume/unstructured_traversal_pass.h"

#include <algorithm>
#include <span>
#include <stdexcept>
#include <string>

#include "mesh/tsfsl/tetrahedron_table.h"
#include "volume/device_vertices.h"

namespace facetray::volume {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

namespace {

// The traversal's parameters: the brick's; the traversal-check slot that a
// failed ray records itself in and the dispatch (x: slot, y: dispatch, 0 the first, z:
// records per slot, w: loop budget per ray, 0 none); the resume buffer's layout (x: list
// word, y: list capacity, z: state word).
struct TraversalPush {
    UnstructuredBrickParams brick;
    glm::uvec4 slotDispatch;
    glm::uvec4 resumeLayout;
};
static_assert(sizeof(TraversalPush) == 128);

// `values` in a texel buffer of `format`, `components` of them to a texel.
template <typename T>
gpu::TexelBuffer texelArray(gpu::Context& context, VkFormat format, uint32_t components, std::span<const T> values) {
    gpu::TexelBuffer texels(context, format, values.size() / components);
    if (!values.empty()) texels.buffer().upload(values);
    return texels;
}

// Writes `values` into `texels`, which is made anew where its format or size differs.
template <typename T>
void replaceTexels(gpu::Context& context, gpu::TexelBuffer& texels, VkFormat format, std::span<const T> values) {
    if (texels.format() != format || texels.buffer().size() != std::max<size_t>(values.size(), 1) * sizeof(T))
        texels = texelArray(context, format, 1, values);
    else if (!values.empty())
        texels.buffer().upload(values.data(), values.size() * sizeof(T));
}

}  // namespace

UnstructuredVolume::UnstructuredVolume(gpu::Context& context, const mesh::bricks::BrickedMesh& bricked,
                                       const std::vector<BrickValues>& brickValues,
                                       const UnstructuredSampling& sampling)
    : UnstructuredVolume(context, bricked, brickValues, std::vector<UnstructuredSampling>(bricked.bricks.size(), sampling)) {}

UnstructuredVolume::UnstructuredVolume(gpu::Context& context, const mesh::bricks::BrickedMesh& bricked,
                                       const std::vector<BrickValues>& brickValues,
                                       const std::vector<UnstructuredSampling>& sampling)
    : context_(context) {
    for (const mesh::bricks::Brick& brick : bricked.bricks) bricks_.push_back(upload(context, brick));
    update(bricked, brickValues, sampling);
}

UnstructuredVolume::UnstructuredVolume(gpu::Context& context, uint32_t brickCount)
    : context_(context), bricks_(brickCount) {}

UnstructuredVolume::DeviceBrick UnstructuredVolume::upload(gpu::Context& context, const mesh::bricks::Brick& brick) {
    // The sampling fields of the parameters and the vertex texels are written by update().
    const std::vector<uint32_t> table =
        brick.tetrahedra ? mesh::tsfsl::tetrahedronTable(brick.tsfsl.words, brick.tsfsl.cellAddress)
                         : std::vector<uint32_t>();
    // Other bricks bind one texel the shader never reads.
    const std::vector<uint32_t> noTable(4, 0u);
    return {makeUnstructuredBrickParams(brick, {}),
            uint32_t(brick.globalCells.size()),
            brick.tsfsl.pointCount,
            uint32_t(brick.boundaryFaces.size()),
            largestFaceTriangleCount(brick.tsfsl.words, brick.boundaryFaces),
            brick.tsfsl.centroidCount > 0,
            brick.tetrahedra,
            texelArray(context, VK_FORMAT_R32_UINT, 1, std::span<const uint32_t>(brick.tsfsl.words)),
            gpu::TexelBuffer(context, VK_FORMAT_R32G32B32A32_SFLOAT, brick.tsfsl.vertexCount()),
            gpu::deviceArray(context, brick.boundaryFaces),
            {},
            texelArray(context, VK_FORMAT_R32G32B32A32_UINT, 4, std::span<const uint32_t>(table.empty() ? noTable : table))};
}

void UnstructuredVolume::setResident(const mesh::bricks::BrickedMesh& bricked, const std::vector<bool>& resident) {
    if (bricked.bricks.size() != bricks_.size() || resident.size() != bricks_.size())
        throw std::invalid_argument("UnstructuredVolume of " + std::to_string(bricks_.size()) + " bricks given " +
                                    std::to_string(bricked.bricks.size()) + " bricks and " +
                                    std::to_string(resident.size()) + " residency flags");
    for (size_t b = 0; b < bricks_.size(); ++b)
        if (!resident[b]) bricks_[b] = {};
    for (size_t b = 0; b < bricks_.size(); ++b)
        if (resident[b] && !bricks_[b].words) bricks_[b] = upload(context_, bricked.bricks[b]);
}

void UnstructuredVolume::update(const mesh::bricks::BrickedMesh& bricked, const std::vector<BrickValues>& brickValues,
                                const UnstructuredSampling& sampling) {
    update(bricked, brickValues, std::vector<UnstructuredSampling>(bricks_.size(), sampling));
}

void UnstructuredVolume::update(const mesh::bricks::BrickedMesh& bricked, const std::vector<BrickValues>& brickValues,
                                const std::vector<UnstructuredSampling>& sampling) {
    if (bricked.bricks.size() != bricks_.size() || brickValues.size() != bricks_.size() ||
        sampling.size() != bricks_.size())
        throw std::invalid_argument("UnstructuredVolume needs its mesh's bricks, one value array and sampling per "
                                    "brick (" + std::to_string(bricks_.size()) + "), got " +
                                    std::to_string(bricked.bricks.size()) + " bricks, " +
                                    std::to_string(brickValues.size()) + " value arrays and " +
                                    std::to_string(sampling.size()) + " samplings");
    for (size_t b = 0; b < bricks_.size(); ++b) {
        if (!(sampling[b].adaptiveThreshold >= 0.0f))
            throw std::invalid_argument("brick " + std::to_string(b) + ": adaptive sampling threshold " +
                                        std::to_string(sampling[b].adaptiveThreshold) + " is negative");
        DeviceBrick& brick = bricks_[b];
        if (!brick.words) continue;  // not resident
        const bool constant = sampling[b].mode == SamplingMode::Constant;
        const size_t expected = constant ? brick.cellCount : brick.pointCount;
        if (brickValues[b].size() != expected)
            throw std::invalid_argument("brick " + std::to_string(b) + " has " + std::to_string(brickValues[b].size()) +
                                        " values, its " + (constant ? "cells" : "points") + " need " +
                                        std::to_string(expected));
        if (constant) {
            // (scalar, DOI) per cell; the vertex texels hold w = 0, written once when the brick
            // comes from point values (or was just uploaded: its parameters say Linear then).
            if (brick.params.mode_counts.x != uint32_t(SamplingMode::Constant))
                brick.vertices.buffer().upload<glm::vec4>(deviceVertices(bricked.bricks[b].tsfsl.vertices, {}));
            replaceTexels(context_, brick.values, VK_FORMAT_R32G32_SFLOAT, std::span<const VertexValue>(brickValues[b]));
        } else {
            // The scalar in each vertex texel's w, the DOI per vertex (device_vertices.h).
            const mesh::tsfsl::PackedTsfsl& tsfsl = bricked.bricks[b].tsfsl;
            const std::vector<VertexValue> values = vertexValues(tsfsl, brickValues[b]);
            brick.vertices.buffer().upload<glm::vec4>(deviceVertices(tsfsl.vertices, values));
            std::vector<float> interest(values.size());
            for (size_t v = 0; v < values.size(); ++v) interest[v] = values[v].y;
            replaceTexels(context_, brick.values, VK_FORMAT_R32_SFLOAT, std::span<const float>(interest));
        }
        brick.params.box_min.w = sampling[b].adaptiveThreshold;
        brick.params.mode_counts.x = uint32_t(sampling[b].mode);
    }
}

RaySetupBrick UnstructuredVolume::raySetupBrick(uint32_t brick) const {
    const DeviceBrick& b = bricks_[brick];
    return {b.words.buffer(),    b.vertices.buffer(), b.boundaryFaces,
            b.boundaryFaceCount, b.maxFaceTriangles,  walkToBox(b.params)};
}

VkDeviceSize UnstructuredVolume::residentBytes() const {
    VkDeviceSize total = 0;
    for (const DeviceBrick& b : bricks_)
        total += b.words.buffer().size() + b.vertices.buffer().size() + b.boundaryFaces.size() + b.values.buffer().size() +
                 b.tetrahedronTable.buffer().size();
    return total;
}

const gpu::ComputePipeline& UnstructuredPipelines::traverse(const TraversalVariant& variant) {
    std::unique_ptr<gpu::ComputePipeline>& pipeline = traverse_[variant];
    if (!pipeline)
        pipeline = std::make_unique<gpu::ComputePipeline>(
            context_, gpu::ComputePipelineDesc{
                          "unstructured_traverse.comp",
                          {gpu::BindingType::StorageBuffer, gpu::BindingType::UniformTexelBuffer,
                           gpu::BindingType::UniformTexelBuffer, gpu::BindingType::UniformTexelBuffer,
                           gpu::BindingType::UniformTexelBuffer, gpu::BindingType::StorageImage,
                           gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                           gpu::BindingType::StorageImage, gpu::BindingType::StorageImage,
                           gpu::BindingType::StorageBuffer, gpu::BindingType::StorageBuffer,
                           gpu::BindingType::UniformTexelBuffer},
                          sizeof(TraversalPush),
                          {uint32_t(variant.sampling), uint32_t(variant.compositing), uint32_t(variant.boundary),
                           uint32_t(variant.fans), uint32_t(variant.tetrahedra)}});
    return *pipeline;
}

TraversalImages addUnstructuredTraversal(FrameGraph& graph, UnstructuredPipelines& pipelines,
                                         const VolumeFrameResources& frame, const UnstructuredVolume& volume,
                                         uint32_t brick, ResourceHandle entryFace, ResourceHandle entryDepth,
                                         ResourceHandle accumulation, ResourceHandle rayInterval,
                                         const TraversalCheckSlot& check, const TraversalResume& resume,
                                         uint32_t width, uint32_t height, const PixelRect& rect) {
    TraversalImages out{accumulation, graph.createImage("exit_depth", {width, height, VK_FORMAT_R32_UINT}), check.failures,
                        resume.buffer};
    const TraversalResumeLayout& layout = resume.resume->layout();
    const uint32_t budget = resume.resume->loopRunsPerRay();
    if (budget != 0 && width * height > layout.listCapacity)
        throw std::invalid_argument("the traversal resume buffer holds " + std::to_string(layout.listCapacity) +
                                    " pixels, the image has " + std::to_string(width * height));
    if (resume.dispatches == 0 || resume.dispatches > layout.recordsPerSlot)
        throw std::invalid_argument("the traversal of brick " + std::to_string(brick) + " asks for " +
                                    std::to_string(resume.dispatches) + " dispatches, the resume buffer has " +
                                    std::to_string(layout.recordsPerSlot));
    TraversalPush push{volume.params(brick), glm::uvec4(check.slot, 0u, layout.recordsPerSlot, budget),
                       glm::uvec4(layout.listWord, layout.listCapacity, layout.stateWord, 0u)};
    push.brick.pixel_rect = glm::ivec4(rect.x0, rect.y0, rect.x1, rect.y1);
    const MarchFrame& marchFrame = frame.frame();
    const gpu::ComputePipeline& pipeline =
        pipelines.traverse({SamplingMode(push.brick.mode_counts.x), MarchMode(marchFrame.mode_table_size.x),
                            BoundaryStyle(uint32_t(marchFrame.boundary.w)), volume.hasFanFaces(brick),
                            volume.hasOnlyTetrahedra(brick)});
    for (uint32_t dispatch = 0; dispatch < resume.dispatches; ++dispatch) {
        push.slotDispatch.y = dispatch;
        // The arguments the previous dispatch counted its waiting rays into.
        const VkDeviceSize argsOffset =
            (VkDeviceSize(check.slot) * layout.recordsPerSlot + std::max(dispatch, 1u) - 1) * kResumeRecordWords *
            sizeof(uint32_t);
        graph.addPass(
            dispatch == 0 ? "tsfsl_traverse" : "tsfsl_resume",
            [&](PassBuilder& b) {
                b.read(entryFace);
                b.read(entryDepth);
                b.read(rayInterval);
                out.accumulation = b.modify(out.accumulation);
                out.exitDepth = dispatch == 0 ? b.write(out.exitDepth) : b.modify(out.exitDepth);
                out.failures = b.modify(out.failures);
                out.resume = b.modify(out.resume);
            },
            [traverse = &pipeline, &frame, &volume, brick, entryFace, entryDepth, acc = out.accumulation,
             exit = out.exitDepth, rayInterval, failures = out.failures, waiting = out.resume, push, rect, dispatch,
             argsOffset](PassContext& ctx) {
                gpu::BoundResource resources[] = {frame.frameBuffer(),    volume.words(brick),  volume.vertices(brick),
                                                  volume.values(brick),   frame.table(),        ctx.image(entryFace),
                                                  ctx.image(entryDepth),  ctx.image(acc),       ctx.image(exit),
                                                  ctx.image(rayInterval), ctx.buffer(failures), ctx.buffer(waiting),
                                                  volume.tetrahedronTable(brick)};
                if (dispatch == 0)
                    traverse->dispatch(ctx.commandBuffer(), resources, &push, gpu::groupCount(rect.width(), 8),
                                       gpu::groupCount(rect.height(), 8));
                else
                    traverse->dispatchIndirect(ctx.commandBuffer(), resources, &push, ctx.buffer(waiting), argsOffset);
            });
    }
    return out;
}

}  // namespace facetray::volume
