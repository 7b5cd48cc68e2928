facetray_add_test(render_tests SOURCES structured_march_test.cpp golden_test.cpp cli_test.cpp traversal_check_test.cpp unstructured_renderer_test.cpp empty_space_test.cpp optical_models_test.cpp doi_render_test.cpp surface_render_test.cpp splat_render_test.cpp camera_change_test.cpp optics_change_test.cpp LIBS facetray_job)
target_compile_definitions(render_tests PRIVATE FACETRAY_BINARY="$<TARGET_FILE:facetray>")
add_dependencies(render_tests facetray)
