add_library(facetray_ray_setup_test_support STATIC ray_setup_support.cpp)
target_include_directories(facetray_ray_setup_test_support PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(facetray_ray_setup_test_support PUBLIC facetray_volume_core)
target_compile_definitions(facetray_ray_setup_test_support PRIVATE
  FACETRAY_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

facetray_add_test(ray_setup_reference_test SOURCES ray_setup_reference_test.cpp
                  LIBS facetray_ray_setup_test_support facetray_tsfsl_test_support)
facetray_add_test(ray_setup_pass_test SOURCES ray_setup_pass_test.cpp
                  LIBS facetray_ray_setup_test_support facetray_tsfsl_test_support facetray_volume)
