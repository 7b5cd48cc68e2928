#include "parallel/distributed_render.h"

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fstream>
#include <iostream>

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include "gpu/context.h"
#include "job/timing_report.h"
#include "job/unstructured_renderer.h"
#include "job/volume_source.h"
#include "parallel/rank_agreement.h"
#include "parallel/rank_part.h"
#include "parallel/sort_last_compositing.h"
#include "volume/unstructured_reference.h"

namespace facetray::parallel {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// What sort-last compositing of accumulation images can combine: a mesh rendered with
// "over" (maximum intensity would need a maximum, not over).
void requireDistributable(const scene::Scene& scene) {
    if (scene.lines || job::isVolumeSource(scene.data.path))
        throw std::runtime_error(scene.data.path + ": only meshes render on several ranks; run it with one process");
    if (scene.render.mode == scene::CompositeMode::MaximumIntensity)
        throw std::runtime_error("render.mode \"mip\" (maximum intensity) is not composited across ranks; run it with one process");
    if (scene.render.quality == scene::Quality::Low)
        throw std::runtime_error(scene.data.path + ": render.quality \"low\" renders in one process only; run it without mpirun");
    if (scene.render.method == scene::RenderMethod::Splats || !scene.slices.empty() || !scene.context.empty())
        throw std::runtime_error(scene.data.path +
                                 ": the splat overview, slices and context geometry render in one process only; "
                                 "run it without mpirun");
}

uint64_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * uint64_t(sysconf(_SC_PAGESIZE));
}

uint64_t peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return uint64_t(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

// Rank 0 receives every rank's document, in rank order.
std::vector<nlohmann::json> gatherJson(MPI_Comm comm, const nlohmann::json& mine) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    const std::string text = mine.dump();
    int length = int(text.size());
    std::vector<int> lengths(size), offsets(size);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm);
    int total = 0;
    for (int r = 0; r < size; ++r) offsets[r] = std::exchange(total, total + lengths[r]);
    std::string all(rank == 0 ? size_t(total) : 0, '\0');
    MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm);
    std::vector<nlohmann::json> documents;
    if (rank == 0)
        for (int r = 0; r < size; ++r) documents.push_back(nlohmann::json::parse(all.substr(offsets[r], lengths[r])));
    return documents;
}

// Every pass's GPU time and invocations summed over the ranks, in the first rank's order.
nlohmann::json summedPasses(const std::vector<nlohmann::json>& ranks) {
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& rank : ranks)
        for (const auto& pass : rank["passes"]) {
            auto same = std::find_if(passes.begin(), passes.end(), [&](const auto& p) { return p["name"] == pass["name"]; });
            if (same == passes.end()) {
                passes.push_back(pass);
                continue;
            }
            for (const char* stat : {"min", "median", "max"})
                (*same)["gpu_ms"][stat] = (*same)["gpu_ms"][stat].get<double>() + pass["gpu_ms"][stat].get<double>();
            (*same)["invocations"] = (*same)["invocations"].get<size_t>() + pass["invocations"].get<size_t>();
        }
    return passes;
}

nlohmann::json summedMemory(const std::vector<nlohmann::json>& ranks) {
    nlohmann::json memory = ranks.front()["memory"];
    for (size_t r = 1; r < ranks.size(); ++r) {
        const auto& other = ranks[r]["memory"];
        memory["resident_bytes"] = memory["resident_bytes"].get<uint64_t>() + other["resident_bytes"].get<uint64_t>();
        for (const char* kind : {"unstructured", "structured", "empty"})
            memory["bricks"][kind] = memory["bricks"][kind].get<uint32_t>() + other["bricks"][kind].get<uint32_t>();
    }
    return memory;
}

}  // namespace

DistributedFrame renderDistributed(const MpiSession& session, const std::function<scene::Scene()>& loadScene) {
    const MPI_Comm world = MPI_COMM_WORLD;
    const int rank = session.rank(), ranks = session.size();
    if (rank != 0) setenv("FACETRAY_QUIET", "1", 1);  // the progress lines once, from rank 0

    std::optional<gpu::Context> context;
    std::unique_ptr<job::UnstructuredRenderer> renderer;
    scene::Scene scene;
    RankPart part;
    std::optional<ReadRankPart> read;  // the part of an OpenFOAM case, read in part
    const Clock::time_point loadStart = Clock::now();
    runOnEveryRank(world, [&] {
        scene = loadScene();
        requireDistributable(scene);
        context.emplace();
        const std::string whole = wholeMeshReason(scene);
        if (whole.empty()) {
            read = readRankPart(scene, uint32_t(rank), uint32_t(ranks), scene.render.max_cells_per_brick);
            part = std::move(read->part);
            return;
        }
        if (rank == 0 && !std::getenv("FACETRAY_QUIET"))
            std::cerr << "every rank reads the whole mesh and cuts its part: " << whole << std::endl;
        part = cutRankPart(job::loadMeshScene(*context, scene), uint32_t(rank), uint32_t(ranks), scene.render.max_cells_per_brick);
    });
    if (read) {
        // A rank read its part alone: the scene is framed by the case's bounds and the field's
        // range over every part (each cell lies in one part at least), alike on every rank.
        glm::vec2 range = read->fieldRange;
        float low = range.x, high = range.y;
        MPI_Allreduce(&range.x, &low, 1, MPI_FLOAT, MPI_MIN, world);
        MPI_Allreduce(&range.y, &high, 1, MPI_FLOAT, MPI_MAX, world);
        range = low <= high ? glm::vec2(low, high) : glm::vec2(0.0f, 1.0f);
        job::fitSceneToData(scene, glm::vec3(read->wholeBounds.lo), glm::vec3(read->wholeBounds.hi), range);
    }
    const mesh::bricks::KdTree rankTree = std::move(part.rankTree);
    const uint64_t ownedCells = part.ownedCells, partCells = part.partCells;
    const size_t bricks = part.bricked.bricks.size();
    runOnEveryRank(world, [&] {
        renderer = std::make_unique<job::UnstructuredRenderer>(
            *context, scene, std::make_shared<const mesh::Mesh>(std::move(part.mesh)), std::move(part.bricked), std::move(part.field),
            part.defaultStep);
        part = {};
    });
    malloc_trim(0);  // the whole mesh's pages back to the system: a rank holds its part from here
    const double loadMs = millisecondsSince(loadStart);

    const Clock::time_point frameStart = Clock::now();
    io::RgbaImage image;
    job::FrameReport frame;
    runOnEveryRank(world, [&] { frame = renderer->renderAccumulation(image); });
    if (const std::string warning = job::depthLayerWarning(frame, scene); !warning.empty())
        std::cerr << "facetray: rank " << rank << ": " << warning << "\n";
    MPI_Barrier(world);  // compositing time without the wait for the slowest rank
    const Clock::time_point compositeStart = Clock::now();
    const std::vector<uint32_t> order = volume::brickOrder(rankTree, renderer->camera());
    compositeRanks(world, order, 0, image);
    const double compositingMs = millisecondsSince(compositeStart);

    nlohmann::json mine = job::timingReport(context->deviceName(), image.width, image.height, {frame}, renderer->memory());
    mine = {{"rank", rank},
            {"view_position", std::find(order.begin(), order.end(), uint32_t(rank)) - order.begin()},
            {"cells_owned", ownedCells},
            {"cells_held", partCells},
            {"mesh_read", read ? "part" : "whole"},
            {"read_peak_bytes", read ? read->readPeakBytes : 0},
            {"bricks", bricks},
            {"load_ms", loadMs},
            {"render_ms", frame.frameMs},
            {"compositing_ms", compositingMs},
            {"peak_rss_bytes", peakResidentBytes()},
            {"rss_bytes", residentBytes()},
            {"passes", mine["passes"]},
            {"memory", mine["memory"]}};
    const std::vector<nlohmann::json> all = gatherJson(world, mine);

    DistributedFrame result;
    result.device = context->deviceName();
    result.frameMs = millisecondsSince(frameStart);
    if (rank != 0) return result;
    renderer->finishOnHost(image);
    result.report = job::timingReport(result.device, image.width, image.height, {}, {});
    result.report["frames"] = 1;
    result.report["frame_ms"] = {{"min", result.frameMs}, {"median", result.frameMs}, {"max", result.frameMs}};
    result.report["passes"] = summedPasses(all);
    result.report["memory"] = summedMemory(all);
    result.report["compositing_ms"] = compositingMs;
    result.report["ranks"] = all;
    result.image = std::move(image);
    return result;
}

}  // namespace facetray::parallel
