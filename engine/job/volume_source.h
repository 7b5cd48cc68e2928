// Regular volumes a scene can name: .nrrd files and the procedural generators
// gen:marschner_lobb?size=N and gen:blobs?size=N&count=K&seed=S.
#pragma once

#include <string>

#include "volume/scalar_grid.h"

namespace facetray::job {

bool isVolumeSource(const std::string& path);
volume::ScalarGrid loadVolume(const std::string& path);

}  // namespace facetray::job
