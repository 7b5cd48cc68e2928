// Steps every rank runs and then agrees on, so that a rank failing (its part of the mesh
// cannot be read, the device runs out of memory) stops every rank instead of leaving the
// others waiting in the next collective: after the step, one reduction says whether any
// rank failed; if so rank 0 gathers the failing ranks' messages and every rank throws.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include <mpi.h>

namespace facetray::parallel {

// On rank 0 the message names every failing rank and its error ("rank 1: a.vtu: ..."); on the
// other ranks it is empty, so the error is printed once (tools/cli/main.cpp prints a
// non-empty one).
class RankFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Runs step; throws RankFailure on every rank when it threw on any. Every rank must call it
// the same number of times (it is a collective).
void runOnEveryRank(MPI_Comm comm, const std::function<void()>& step);

}  // namespace facetray::parallel
