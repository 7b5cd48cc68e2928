// `mpirun -np K facetray render SCENE` (docs/architecture.md, "Rendering with MPI"): every
// rank loads the scene and cuts its part of the mesh (rank_part.h), builds and renders its
// bricks into an accumulation image; the images are composited in view order
// (sort_last_compositing.h) and rank 0 finishes the image over the background and holds the
// timing report, with a "ranks" array of per-rank times and memory.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/image_file.h"
#include "parallel/mpi_session.h"
#include "scene/scene.h"

namespace facetray::parallel {

struct DistributedFrame {
    io::RgbaImage image;     // on rank 0: the finished colour image
    nlohmann::json report;   // on rank 0: the timing report
    double frameMs = 0.0;    // rendering and compositing, wall clock of rank 0
    std::string device;
};

// loadScene runs on every rank inside the first agreed step, so its errors (a bad scene file,
// a refused option) stop every rank like a failed load. Throws RankFailure (rank_agreement.h),
// its error printed.
DistributedFrame renderDistributed(const MpiSession& session, const std::function<scene::Scene()>& loadScene);

}  // namespace facetray::parallel
