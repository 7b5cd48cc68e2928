# The frame graph: pass ordering, culling, transient allocation, barriers, timing.
add_library(facetray_graph STATIC frame_graph.cpp)
target_link_libraries(facetray_graph PUBLIC facetray_gpu)
