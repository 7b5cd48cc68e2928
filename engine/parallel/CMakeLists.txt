# Rendering one mesh on several processes (docs/architecture.md, "Rendering with MPI").
# Plain C++ and always built: the "over" operator and the cutting of a rank's part, which
# tests check in one process.
add_library(facetray_parallel_core STATIC over_compositing.cpp rank_part.cpp)
target_include_directories(facetray_parallel_core PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(facetray_parallel_core PUBLIC facetray_job)

# The MPI side (FACETRAY_MPI, on when Debian's OpenMPI is found).
if(FACETRAY_MPI)
  add_library(facetray_parallel STATIC mpi_session.cpp rank_agreement.cpp sort_last_compositing.cpp distributed_render.cpp)
  target_link_libraries(facetray_parallel PUBLIC facetray_parallel_core MPI::MPI_CXX)
  # The C API only: OpenMPI's deprecated C++ bindings are neither needed nor warning-free.
  target_compile_definitions(facetray_parallel PUBLIC OMPI_SKIP_MPICXX=1)
endif()
