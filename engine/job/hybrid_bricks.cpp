#include "job/hybrid_bricks.h"

#include <algorithm>
#include <cstring>

#include "volume/boundary_shell.h"
#include "volume/brick_importance.h"
#include "volume/device_vertices.h"
#include "volume/empty_space.h"

namespace facetray::job {

using volume::BrickKind;

namespace {

uint64_t hashValues(const volume::BrickValues& values) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    for (size_t i = 0; i < values.size() * sizeof(glm::vec2); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
    return h;
}

volume::ResampleGrid gridOf(const mesh::bricks::Brick& brick, glm::uvec3 resolution) {
    return {glm::vec3(brick.box.lo), glm::vec3(brick.box.hi), resolution};
}

}  // namespace

HybridBricks::HybridBricks(gpu::Context& context, const mesh::bricks::BrickedMesh& bricked, volume::CellShapes shapes,
                           const Settings& settings)
    : context_(context),
      bricked_(bricked),
      shapes_(std::move(shapes)),
      settings_(settings),
      unstructured_(context, uint32_t(bricked.bricks.size())),
      hostShells_(bricked.bricks.size()),
      shells_(bricked.bricks.size()),
      voxels_(bricked.bricks.size()),
      occupancy_(bricked.bricks.size()),
      occupancyWords_(bricked.bricks.size()),
      grids_(bricked.bricks.size()),
      sampledHash_(bricked.bricks.size(), 0),
      resamplePipelines_(context) {
    for (const mesh::bricks::Brick& brick : bricked.bricks) shellBytes_.push_back(volume::boundaryShellBytes(brick));
}

std::vector<volume::BrickDemand> HybridBricks::demand(const BrickInputs& inputs) const {
    std::vector<volume::BrickDemand> out(bricked_.bricks.size());
    for (size_t b = 0; b < out.size(); ++b) {
        const mesh::bricks::Brick& brick = bricked_.bricks[b];
        const volume::BrickValues& cells = inputs.cellValues[b];
        volume::BrickDemand& d = out[b];
        const bool hidden = b < inputs.hidden.size() && inputs.hidden[b];
        d.interest = !hidden && (std::any_of(cells.begin(), cells.end(), [](const glm::vec2& v) { return v.y > 0.0f; }) ||
                                 std::any_of(inputs.values[b].begin(), inputs.values[b].end(),
                                             [](const glm::vec2& v) { return v.y > 0.0f; }));
        d.importance = volume::brickImportance(cells, inputs.scalarRange).value();
        d.unstructuredBytes = volume::unstructuredDeviceBytes(brick, inputs.sampling[b].mode);
        d.shellBytes = shellBytes_[b];
        d.resolution = std::max(settings_.resampleScale, 1u) * volume::resampleResolution(uint32_t(brick.globalCells.size()), brick.box.extent());
        d.cells = uint32_t(brick.globalCells.size());
    }
    return out;
}

void HybridBricks::classify(const BrickInputs& inputs) {
    const size_t n = bricked_.bricks.size();
    if (inputs.values.size() != n || inputs.sampling.size() != n || inputs.cellValues.size() != n)
        throw std::invalid_argument("HybridBricks needs values, sampling and cell values for each of its " +
                                    std::to_string(n) + " bricks");
    const std::vector<volume::BrickDemand> need = demand(inputs);
    volume::MemoryPlan next = volume::planMemory(need, settings_.budgetBytes, settings_.drawBoundary, settings_.allResampled);
    reuse_ = {};

    // Free what the new plan does not keep, before anything new is allocated.
    auto needsShell = [&](const volume::BrickPlan& p) {
        return p.kind == BrickKind::Structured || (p.kind == BrickKind::Empty && settings_.drawBoundary);
    };
    for (size_t b = 0; b < n; ++b) {
        const volume::BrickPlan& p = next.bricks[b];
        if (p.kind != BrickKind::Structured || (grids_[b] && grids_[b]->resolution != p.resolution)) {
            voxels_[b] = {};
            occupancy_[b] = {};
            occupancyWords_[b].clear();
            grids_[b].reset();
        }
        if (!needsShell(p)) shells_[b].reset();
    }
    std::vector<bool> resident(n);
    for (size_t b = 0; b < n; ++b) {
        resident[b] = next.bricks[b].kind == BrickKind::Unstructured;
        reuse_.kept += resident[b] && unstructured_.resident(uint32_t(b)) ? 1 : 0;
        reuse_.uploaded += resident[b] && !unstructured_.resident(uint32_t(b)) ? 1 : 0;
    }
    plan_ = std::move(next);
    unstructured_.setResident(bricked_, resident);
    unstructured_.update(bricked_, inputs.values, inputs.sampling);
    notePeak();

    std::vector<uint32_t> toSample;
    for (size_t b = 0; b < n; ++b) {
        const volume::BrickPlan& p = plan_.bricks[b];
        if (needsShell(p) && !shells_[b]) {
            if (!hostShells_[b]) hostShells_[b] = std::make_unique<volume::BoundaryShell>(volume::makeBoundaryShell(bricked_.bricks[b]));
            shells_[b] = std::make_unique<volume::ShellBuffers>(context_, *hostShells_[b]);
        }
        if (p.kind != BrickKind::Structured) continue;
        const bool fresh = !grids_[b];
        if (fresh) {
            grids_[b] = gridOf(bricked_.bricks[b], p.resolution);
            voxels_[b] = gpu::Buffer(context_, volume::bufferBytes(volume::voxelCount(p.resolution), volume::kBytesPerVoxel));
            occupancy_[b] = gpu::Buffer(context_, volume::bufferBytes(volume::occupancyWordCount(p.resolution), sizeof(uint32_t)));
        }
        const uint64_t hash = hashValues(inputs.cellValues[b]);
        if (fresh || hash != sampledHash_[b]) {
            toSample.push_back(uint32_t(b));
            sampledHash_[b] = hash;
        }
        reuse_.kept += fresh ? 0 : 1;
        reuse_.uploaded += fresh ? 1 : 0;
    }
    notePeak();
    resample(toSample, inputs);
    updateOccupancy(inputs.frame, inputs.table);
}

void HybridBricks::updateOccupancy(const volume::MarchFrame* frame, std::span<const glm::vec4> table) {
    for (size_t b = 0; b < bricked_.bricks.size(); ++b) {
        occupancyWords_[b].clear();
        if (kind(uint32_t(b)) != BrickKind::Structured || !frame) continue;
        const volume::ResampledBrickParams p = params(uint32_t(b), false);
        occupancyWords_[b] = volume::resampledOccupancyWords(downloadVoxels(uint32_t(b)), glm::uvec3(p.resolution),
                                                             glm::vec3(p.voxelScale), *frame, table);
        occupancy_[b].upload<uint32_t>(occupancyWords_[b]);
    }
}

void HybridBricks::resample(const std::vector<uint32_t>& bricks, const BrickInputs& inputs) {
    if (bricks.empty()) return;
    uint64_t voxels = 0, cells = 0;
    for (uint32_t b : bricks) {
        voxels = std::max(voxels, volume::voxelCount(grids_[b]->resolution));
        cells = std::max<uint64_t>(cells, bricked_.bricks[b].globalCells.size());
    }
    // Scratch within the plan's scratchBytes (the largest structured brick's).
    gpu::Buffer sums(context_, volume::bufferBytes(voxels, volume::kScratchBytesPerVoxel));
    gpu::Buffer splats(context_, volume::bufferBytes(cells, volume::kScratchBytesPerCell));
    notePeak(sums.size() + splats.size());
    graph::ResourcePool pool(context_);
    for (uint32_t b : bricks) {
        const volume::BrickSplats brickSplats =
            volume::makeBrickSplats(bricked_.bricks[b], shapes_, inputs.cellValues[b], *grids_[b]);
        if (!brickSplats.splats.empty())
            splats.upload(brickSplats.splats.data(), brickSplats.splats.size() * sizeof(volume::Splat));
        graph::FrameGraph graph;
        const graph::ResourceHandle out = volume::addResampleSplat(
            graph, resamplePipelines_, graph.importBuffer("splats", splats), graph.importBuffer("splat_sums", sums),
            graph.importBuffer("voxels", voxels_[b]), *grids_[b], brickSplats);
        graph.markOutput(out);
        graph.execute(context_, pool, {.timestamps = false});
        ++reuse_.resampled;
    }
}

const gpu::Buffer& HybridBricks::voxels(uint32_t brick) const {
    return kind(brick) == BrickKind::Structured ? voxels_[brick] : shells_[brick]->vertices;
}

const gpu::Buffer& HybridBricks::occupancy(uint32_t brick) const {
    return occupancyWords_[brick].empty() ? voxels(brick) : occupancy_[brick];
}

std::vector<glm::vec2> HybridBricks::downloadVoxels(uint32_t brick) const {
    if (kind(brick) != BrickKind::Structured) return {};
    return voxels_[brick].download<glm::vec2>();
}

volume::ResampledBrickParams HybridBricks::params(uint32_t brick, bool tint) const {
    const mesh::Bounds& box = bricked_.bricks[brick].box;
    volume::ResampledBrickParams p = volume::makeResampledBrickParams(box, grids_[brick] ? &*grids_[brick] : nullptr, tint);
    p.resolution.w = occupancyWords_[brick].empty() ? 0u : 1u;
    return p;
}

VkDeviceSize HybridBricks::residentBytes() const {
    VkDeviceSize total = unstructured_.residentBytes();
    for (const auto& s : shells_) total += s ? s->bytes() : 0;
    for (const gpu::Buffer& v : voxels_) total += v.size();
    for (const gpu::Buffer& o : occupancy_) total += o.size();
    return total;
}

void HybridBricks::notePeak(VkDeviceSize extra) { peakBytes_ = std::max(peakBytes_, residentBytes() + extra); }

BrickCounts HybridBricks::counts() const {
    BrickCounts c;
    for (const volume::BrickPlan& p : plan_.bricks)
        ++(p.kind == BrickKind::Unstructured ? c.unstructured : p.kind == BrickKind::Structured ? c.structured : c.empty);
    return c;
}

}  // namespace facetray::job
