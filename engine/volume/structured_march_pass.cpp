#include "volume/structured_march_pass.h"

#include <algorithm>
#include <numeric>

#include "gpu/context.h"

namespace facetray::volume {

using graph::FrameGraph;
using graph::PassBuilder;
using graph::PassContext;
using graph::ResourceHandle;

namespace {

void split(const ScalarGrid& grid, glm::uvec3 first, glm::uvec3 dims, size_t maxVoxels, std::vector<GridBrick>& out) {
    size_t voxels = size_t(dims.x) * dims.y * dims.z;
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (dims[a] > dims[axis]) axis = a;
    if (voxels <= maxVoxels || dims[axis] < 3) {
        GridBrick brick;
        brick.firstVoxel = first;
        brick.dims = dims;
        const glm::vec3 lo = grid.position(first.x, first.y, first.z);
        const glm::uvec3 last = first + dims - 1u;
        const glm::vec3 hi = grid.position(last.x, last.y, last.z);
        brick.params = makeMarchBrick(lo, hi, dims, 0);
        out.push_back(brick);
        return;
    }
    // Both halves keep the middle voxel plane, so each interpolates on its own.
    glm::uvec3 lowDims = dims, highFirst = first, highDims = dims;
    lowDims[axis] = dims[axis] / 2 + 1;
    highFirst[axis] = first[axis] + lowDims[axis] - 1;
    highDims[axis] = dims[axis] - lowDims[axis] + 1;
    split(grid, first, lowDims, maxVoxels, out);
    split(grid, highFirst, highDims, maxVoxels, out);
}

}  // namespace

std::vector<GridBrick> splitGrid(const ScalarGrid& grid, size_t maxVoxels) {
    std::vector<GridBrick> bricks;
    split(grid, glm::uvec3(0), grid.dims, std::max<size_t>(maxVoxels, 8), bricks);
    return bricks;
}

std::vector<float> brickVoxels(const ScalarGrid& grid, const GridBrick& brick) {
    std::vector<float> values;
    values.reserve(size_t(brick.dims.x) * brick.dims.y * brick.dims.z);
    for (uint32_t k = 0; k < brick.dims.z; ++k)
        for (uint32_t j = 0; j < brick.dims.y; ++j) {
            const float* row = &grid.values[grid.index(brick.firstVoxel.x, brick.firstVoxel.y + j, brick.firstVoxel.z + k)];
            values.insert(values.end(), row, row + brick.dims.x);
        }
    return values;
}

std::vector<uint32_t> frontToBack(const std::vector<GridBrick>& bricks, const scene::Camera& camera) {
    // For disjoint boxes of one kD split, ordering by the view-space depth of each box's
    // nearest point is a valid visibility order along every ray of the view.
    const glm::vec3 forward = camera.forward();
    std::vector<float> depth(bricks.size());
    for (size_t i = 0; i < bricks.size(); ++i) {
        const glm::vec3 lo(bricks[i].params.bounds_min), hi(bricks[i].params.bounds_max);
        if (camera.projection == scene::Projection::Orthographic) {
            const glm::vec3 nearest(forward.x > 0 ? lo.x : hi.x, forward.y > 0 ? lo.y : hi.y, forward.z > 0 ? lo.z : hi.z);
            depth[i] = glm::dot(nearest - camera.position, forward);
        } else {
            const glm::vec3 nearest = glm::clamp(camera.position, lo, hi);
            depth[i] = glm::length(nearest - camera.position);
        }
    }
    std::vector<uint32_t> order(bricks.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return depth[a] < depth[b]; });
    return order;
}

VolumeFrameResources::VolumeFrameResources(gpu::Context& context)
    : context_(context), frame_(context, sizeof(MarchFrame)) {}

void VolumeFrameResources::update(const MarchFrame& frame, const std::vector<glm::vec4>& table) {
    hostFrame_ = frame;
    frame_.upload(&frame, sizeof(frame));
    const VkDeviceSize bytes = table.size() * sizeof(glm::vec4);
    if (table_.buffer().size() != bytes) table_ = gpu::TexelBuffer(context_, VK_FORMAT_R32G32B32A32_SFLOAT, table.size());
    table_.buffer().upload(table.data(), bytes);
}

StructuredVolume::StructuredVolume(gpu::Context& context, const ScalarGrid& grid, size_t maxBrickVoxels)
    : context_(context),
      bricks_(splitGrid(grid, std::min<size_t>(maxBrickVoxels, context.properties().limits.maxTexelBufferElements))) {
    for (const GridBrick& brick : bricks_) {
        std::vector<float> values = brickVoxels(grid, brick);
        voxels_.emplace_back(context, VK_FORMAT_R32_SFLOAT, values.size());
        voxels_.back().buffer().upload<float>(values);
        macroCells_.push_back(buildMacroCells(values, brick.dims));
    }
}

void StructuredVolume::updateOccupancy(const MarchFrame& frame, std::span<const glm::vec4> table) {
    occupancy_.clear();
    for (size_t b = 0; b < bricks_.size(); ++b) {
        const std::vector<uint32_t> words = occupancyWords(macroCells_[b], bricks_[b].params, frame, table);
        occupancy_.emplace_back(context_, words.size() * sizeof(uint32_t));
        occupancy_.back().upload<uint32_t>(words);
    }
}

VkDeviceSize StructuredVolume::residentBytes() const {
    VkDeviceSize total = 0;
    for (const gpu::TexelBuffer& b : voxels_) total += b.buffer().size();
    for (const gpu::Buffer& b : occupancy_) total += b.size();
    return total;
}

VolumePipelines::VolumePipelines(gpu::Context& context)
    : march_(context, {"march_structured.comp",
                       {gpu::BindingType::StorageBuffer, gpu::BindingType::UniformTexelBuffer,
                        gpu::BindingType::UniformTexelBuffer, gpu::BindingType::StorageImage,
                        gpu::BindingType::StorageBuffer},
                       sizeof(MarchBrick)}),
      finish_(context, {"finish_composite.comp",
                        {gpu::BindingType::StorageBuffer, gpu::BindingType::UniformTexelBuffer,
                         gpu::BindingType::StorageImage, gpu::BindingType::StorageImage}}) {}

ResourceHandle addClearAccumulation(FrameGraph& graph, ResourceHandle accumulation) {
    graph.addPass(
        "clear_accumulation", [&](PassBuilder& b) { accumulation = b.write(accumulation); },
        [accumulation](PassContext& ctx) {
            const float zero[4] = {0, 0, 0, 0};
            ctx.image(accumulation).recordClear(ctx.commandBuffer(), zero);
        });
    return accumulation;
}

ResourceHandle addStructuredMarch(FrameGraph& graph, const VolumePipelines& pipelines, const VolumeFrameResources& frame,
                                  const StructuredVolume& volume, const std::vector<uint32_t>& order,
                                  ResourceHandle accumulation, uint32_t width, uint32_t height) {
    for (uint32_t b : order) {
        graph.addPass(
            "march_structured", [&](PassBuilder& builder) { accumulation = builder.modify(accumulation); },
            [&pipelines, &frame, &volume, b, accumulation, width, height](PassContext& ctx) {
                gpu::BoundResource resources[] = {frame.frameBuffer(), volume.voxels(b), frame.table(),
                                                  ctx.image(accumulation), volume.occupancy(b)};
                pipelines.march().dispatch(ctx.commandBuffer(), resources, &volume.bricks()[b].params,
                                           gpu::groupCount(width, 8), gpu::groupCount(height, 8));
            });
    }
    return accumulation;
}

ResourceHandle addFinishComposite(FrameGraph& graph, const VolumePipelines& pipelines, const VolumeFrameResources& frame,
                                  ResourceHandle accumulation, ResourceHandle color, uint32_t width, uint32_t height) {
    graph.addPass(
        "finish_composite",
        [&](PassBuilder& b) {
            b.read(accumulation);
            color = b.write(color);
        },
        [&pipelines, &frame, accumulation, color, width, height](PassContext& ctx) {
            gpu::BoundResource resources[] = {frame.frameBuffer(), frame.table(), ctx.image(accumulation),
                                              ctx.image(color)};
            pipelines.finish().dispatch(ctx.commandBuffer(), resources, nullptr, gpu::groupCount(width, 8),
                                        gpu::groupCount(height, 8));
        });
    return color;
}

}  // namespace facetray::volume
