#include "parallel/sort_last_compositing.h"

#include <algorithm>

#include "parallel/over_compositing.h"

namespace facetray::parallel {

namespace {

// MPI's user function computes inout = in (op) inout, `in` coming from the lower rank: here
// the nearer part.
void overOperator(void* in, void* inout, int* length, MPI_Datatype*) {
    compositeOver(static_cast<const float*>(in), static_cast<float*>(inout), size_t(*length));
}

}  // namespace

void compositeRanks(MPI_Comm world, std::span<const uint32_t> frontToBack, int root, io::RgbaImage& image) {
    int rank = 0;
    MPI_Comm_rank(world, &rank);
    const auto position = [&](int r) {
        return int(std::find(frontToBack.begin(), frontToBack.end(), uint32_t(r)) - frontToBack.begin());
    };
    MPI_Comm viewOrder;
    MPI_Comm_split(world, 0, position(rank), &viewOrder);
    MPI_Datatype pixel;
    MPI_Type_contiguous(4, MPI_FLOAT, &pixel);
    MPI_Type_commit(&pixel);
    MPI_Op over;
    MPI_Op_create(&overOperator, /*commute=*/0, &over);

    const int pixels = int(image.pixels.size() / 4);
    float* data = image.pixels.data();
    if (rank == root)
        MPI_Reduce(MPI_IN_PLACE, data, pixels, pixel, over, position(root), viewOrder);
    else
        MPI_Reduce(data, nullptr, pixels, pixel, over, position(root), viewOrder);

    MPI_Op_free(&over);
    MPI_Type_free(&pixel);
    MPI_Comm_free(&viewOrder);
}

}  // namespace facetray::parallel
