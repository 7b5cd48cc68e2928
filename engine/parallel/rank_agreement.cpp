#include "parallel/rank_agreement.h"

#include <vector>

namespace facetray::parallel {

void runOnEveryRank(MPI_Comm comm, const std::function<void()>& step) {
    std::string error;
    try {
        step();
    } catch (const std::exception& e) {
        error = *e.what() ? e.what() : "failed";
    }
    int failed = error.empty() ? 0 : 1, anyFailed = 0;
    MPI_Allreduce(&failed, &anyFailed, 1, MPI_INT, MPI_MAX, comm);
    if (!anyFailed) return;

    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    int length = static_cast<int>(error.size());
    std::vector<int> lengths(size), offsets(size);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm);
    int total = 0;
    for (int r = 0; r < size; ++r) {
        offsets[r] = total;
        total += lengths[r];
    }
    std::string all(rank == 0 ? size_t(total) : 0, '\0');
    MPI_Gatherv(error.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm);
    if (rank != 0) throw RankFailure("");
    std::string message;
    for (int r = 0; r < size; ++r) {
        if (lengths[r] == 0) continue;
        if (!message.empty()) message += "; ";
        message += "rank " + std::to_string(r) + " of " + std::to_string(size) + ": " + all.substr(offsets[r], lengths[r]);
    }
    throw RankFailure(message);
}

}  // namespace facetray::parallel
