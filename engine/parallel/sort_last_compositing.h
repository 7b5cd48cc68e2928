// Sort-last compositing of every rank's accumulation image with MPI's own reduction: the ranks
// are renumbered in the order the view meets their boxes (the kD tree's front-to-back order
// of its rank leaves), and MPI_Reduce combines the images with the non-commutative "over"
// operator (over_compositing.h), which MPI applies in that rank order. MPI chooses the
// reduction's schedule (a tree of log2 K steps for small images, reduce-scatter and gather
// for large ones); every rank sends and receives about one image.
#pragma once

#include <cstdint>
#include <span>

#include <mpi.h>

#include "io/image_file.h"

namespace facetray::parallel {

// frontToBack: world ranks in view order. On world rank `root`, `image` becomes the
// composite of every rank's image; elsewhere its contents are left unspecified.
void compositeRanks(MPI_Comm world, std::span<const uint32_t> frontToBack, int root, io::RgbaImage& image);

}  // namespace facetray::parallel
