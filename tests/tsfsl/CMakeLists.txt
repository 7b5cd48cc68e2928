add_library(facetray_tsfsl_test_support STATIC test_meshes.cpp tsfsl_checks.cpp)
target_include_directories(facetray_tsfsl_test_support PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(facetray_tsfsl_test_support PUBLIC facetray_tsfsl GTest::gtest)

facetray_add_test(tsfsl_test SOURCES tsfsl_test.cpp LIBS facetray_tsfsl_test_support)
facetray_add_test(tetrahedron_table_test SOURCES tetrahedron_table_test.cpp LIBS facetray_tsfsl_test_support)
facetray_add_test(bricks_test SOURCES bricks_test.cpp LIBS facetray_tsfsl_test_support)
facetray_add_test(statistics_test SOURCES statistics_test.cpp LIBS facetray_tsfsl_test_support)
facetray_add_test(real_meshes_test SOURCES real_meshes_test.cpp LIBS facetray_tsfsl_test_support)
if(TARGET facetray_io_gltf)
  find_package(TinyGLTF REQUIRED)  # the test reads the file back
  facetray_add_test(gltf_export_test SOURCES gltf_export_test.cpp LIBS facetray_io_gltf facetray_tsfsl_test_support TinyGLTF::TinyGLTF)
  facetray_add_test(gltf_import_test SOURCES gltf_import_test.cpp LIBS facetray_io_gltf facetray_tsfsl_test_support)
endif()
