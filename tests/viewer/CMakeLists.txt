facetray_add_test(viewer_controls_tests SOURCES camera_controls_test.cpp event_script_test.cpp view_brush_test.cpp transfer_edits_test.cpp LIBS facetray_viewer)

# The window itself needs an X server: a virtual one from xvfb-run (Debian's xvfb).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  facetray_add_test(viewer_screenshot_tests SOURCES screenshot_test.cpp script_test.cpp LIBS facetray_viewer)
  target_compile_definitions(viewer_screenshot_tests PRIVATE FACETRAY_BINARY="$<TARGET_FILE:facetray>"
                             FACETRAY_XVFB_RUN="${XVFB_RUN}")
  add_dependencies(viewer_screenshot_tests facetray)
endif()
