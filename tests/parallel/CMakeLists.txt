# Rendering on several processes: what needs no MPI runs in one process, always.
facetray_add_test(parallel_core_test SOURCES over_compositing_test.cpp rank_part_test.cpp rank_part_read_test.cpp
                  LIBS facetray_parallel_core facetray_unstructured_test_support)
