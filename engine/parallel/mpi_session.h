// MPI for `facetray render` under a launcher (mpirun). MPI is initialised only when a
// launcher started the process, so a run without mpirun never touches MPI and renders
// exactly as a build without it.
#pragma once

namespace facetray::parallel {

// OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx and PMI launchers (srun, MPICH) their own.
bool launchedByMpi();

// MPI_Init on construction, MPI_Finalize on destruction (after an error too, once every rank
// agreed on it: rank_agreement.h).
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0, size_ = 1;
};

}  // namespace facetray::parallel
