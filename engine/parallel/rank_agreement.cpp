#include "parallel/rank_agreement.h"

#include <algorithm>
#include <iostream>
#include <utility>
#include <vector>

namespace facetray::parallel {

namespace {

// "rank 2", "ranks 0-3", "ranks 0-2, 5": increasing ranks with runs collapsed.
std::string rankList(const std::vector<int>& ranks) {
    std::string list = ranks.size() == 1 ? "rank " : "ranks ";
    for (size_t i = 0; i < ranks.size();) {
        size_t j = i;
        while (j + 1 < ranks.size() && ranks[j + 1] == ranks[j] + 1) ++j;
        if (i > 0) list += ", ";
        list += std::to_string(ranks[i]);
        if (j > i) list.append("-").append(std::to_string(ranks[j]));
        i = j + 1;
    }
    return list;
}

}  // namespace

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
    if (rank != 0) {
        MPI_Barrier(comm);  // until rank 0 has printed
        throw RankFailure("");
    }
    // Each distinct error once, with the ranks that gave it.
    std::vector<std::pair<std::string, std::vector<int>>> errors;
    for (int r = 0; r < size; ++r) {
        if (lengths[r] == 0) continue;
        std::string text = all.substr(offsets[r], lengths[r]);
        auto same = std::find_if(errors.begin(), errors.end(), [&](const auto& e) { return e.first == text; });
        if (same == errors.end()) same = errors.insert(errors.end(), {std::move(text), {}});
        same->second.push_back(r);
    }
    std::string message;
    for (const auto& [text, ranks] : errors)
        message.append(message.empty() ? "" : "; ").append(rankList(ranks)).append(" of " + std::to_string(size) + ": ").append(text);
    std::cerr << "facetray: " << message << std::endl;
    MPI_Barrier(comm);
    throw RankFailure(message);
}

}  // namespace facetray::parallel
