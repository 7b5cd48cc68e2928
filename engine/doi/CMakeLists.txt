# Plain C++ (no Vulkan): brushes, the feature definition tree and its evaluation.
add_library(facetray_doi STATIC feature_tree.cpp view_doi.cpp similarity_brush.cpp)
target_include_directories(facetray_doi PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(facetray_doi PUBLIC glm::glm Threads::Threads)
