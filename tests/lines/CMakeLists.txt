facetray_add_test(lines_core_test
  SOURCES csv_reader_test.cpp synthetic_filter_test.cpp binning_test.cpp tensor_accumulation_test.cpp
          diffusion_test.cpp noise_compositing_test.cpp four_level_test.cpp point_views_test.cpp binned_time_series_test.cpp
  LIBS facetray_lines_core)
facetray_add_test(lines_pass_test SOURCES line_passes_test.cpp LIBS facetray_lines)
facetray_add_test(lines_renderer_test SOURCES line_renderer_test.cpp LIBS facetray_job)
facetray_add_test(lines_cli_test SOURCES line_cli_test.cpp LIBS facetray_io)
target_compile_definitions(lines_cli_test PRIVATE FACETRAY_BINARY="$<TARGET_FILE:facetray>")
add_dependencies(lines_cli_test facetray)
facetray_add_test(lines_linked_doi_test SOURCES linked_doi_test.cpp LIBS facetray_job)
facetray_add_test(lines_view_layout_test SOURCES view_layout_test.cpp LIBS facetray_job)
