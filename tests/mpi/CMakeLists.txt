# mpirun on localhost (FACETRAY_MPI builds only): the composited image against one process,
# and a failing rank.
if(FACETRAY_MPI)
  facetray_add_test(mpi_render_test SOURCES mpi_render_test.cpp LIBS facetray_io nlohmann_json::nlohmann_json)
  target_compile_definitions(mpi_render_test PRIVATE FACETRAY_BINARY="$<TARGET_FILE:facetray>"
                             FACETRAY_MPIRUN="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_render_test facetray)
endif()
