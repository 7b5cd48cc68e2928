facetray_add_test(graph_tests SOURCES frame_graph_test.cpp LIBS facetray_graph)
facetray_add_test(gpu_tests SOURCES context_test.cpp LIBS facetray_gpu)
