add_library(facetray_unstructured_test_support STATIC unstructured_support.cpp)
target_include_directories(facetray_unstructured_test_support PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(facetray_unstructured_test_support PRIVATE
  FACETRAY_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(facetray_unstructured_test_support PUBLIC facetray_volume_core facetray_ray_setup_test_support
                      facetray_tsfsl_test_support)

facetray_add_test(unstructured_cell_test SOURCES cell_crossing_test.cpp device_vertices_test.cpp mean_value_test.cpp
                  traversal_budget_test.cpp
                  LIBS facetray_unstructured_test_support)
facetray_add_test(unstructured_reference_test SOURCES reference_render_test.cpp boundary_model_test.cpp
                  LIBS facetray_unstructured_test_support)
facetray_add_test(unstructured_pass_test SOURCES traversal_pass_test.cpp traversal_failure_test.cpp single_ray_gpu.cpp
                  LIBS facetray_unstructured_test_support facetray_volume facetray_io)
