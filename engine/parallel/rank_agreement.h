// Steps every rank runs and then agrees on, so that a rank failing (its part of the mesh
// cannot be read, the device runs out of memory) stops every rank instead of leaving the
// others waiting in the next collective: after the step, one reduction says whether any
// rank failed; if so rank 0 gathers the failing ranks' messages and every rank throws.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include <mpi.h>

namespace facetray::parallel {

// Thrown on every rank once the failure has been printed: what() is empty, so the command
// line prints nothing more (tools/cli/main.cpp); message() holds what rank 0 printed.
class RankFailure : public std::runtime_error {
public:
    explicit RankFailure(std::string message) : std::runtime_error(""), message_(std::move(message)) {}
    const std::string& message() const { return message_; }

private:
    std::string message_;
};

// Runs step; when it threw on any rank, rank 0 prints each distinct error once on stderr with
// the ranks that failed with it ("facetray: rank 2 of 4: case: no such file or directory",
// "facetray: ranks 0-3 of 4: ...") before any rank goes on (mpirun ends the whole job at the
// first nonzero exit, which could cut off a message printed later), and every rank throws
// RankFailure. Every rank must call it the same number of times (it is a collective).
void runOnEveryRank(MPI_Comm comm, const std::function<void()>& step);

}  // namespace facetray::parallel
