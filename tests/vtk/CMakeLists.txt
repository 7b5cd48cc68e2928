facetray_add_test(cell_builder_test SOURCES cell_builder_test.cpp LIBS facetray_mesh)

# The reader tests compare with files VTK itself writes at test time (a CTest fixture),
# where /usr/bin/python3 has VTK (Debian's python3-vtk9); otherwise those tests skip.
set(FACETRAY_VTK_TEST_FILES ${CMAKE_CURRENT_BINARY_DIR}/vtk-files)
facetray_add_test(vtk_reader_test SOURCES vtk_reader_test.cpp LIBS facetray_mesh nlohmann_json::nlohmann_json)
target_compile_definitions(vtk_reader_test PRIVATE FACETRAY_VTK_TEST_FILES="${FACETRAY_VTK_TEST_FILES}")

execute_process(COMMAND /usr/bin/python3 -c "import vtk" RESULT_VARIABLE FACETRAY_PYTHON_VTK_MISSING OUTPUT_QUIET ERROR_QUIET)
if(FACETRAY_PYTHON_VTK_MISSING)
  message(STATUS "/usr/bin/python3 cannot import vtk: the VTK file reader tests will skip")
else()
  # hotRoomDual, converted by VTK's OpenFOAM reader, is the real polyhedral mesh among them.
  set(hot_room ${PROJECT_SOURCE_DIR}/../shared/data/hotRoomDual)
  if(NOT EXISTS ${hot_room}/system/controlDict)
    set(hot_room "")
  endif()
  add_test(NAME make_vtk_test_files
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/make_vtk_test_files.py ${FACETRAY_VTK_TEST_FILES} ${hot_room})
  set_tests_properties(make_vtk_test_files PROPERTIES FIXTURES_SETUP facetray_vtk_files)
  # gtest_discover_tests lists the discovered names in vtk_reader_test_TESTS in its CTest
  # include file; this one, included after it, makes each of them need the files.
  set(fixture_script ${CMAKE_CURRENT_BINARY_DIR}/vtk_reader_fixture.cmake)
  file(WRITE ${fixture_script}
    "if(vtk_reader_test_TESTS)\n  set_tests_properties(\${vtk_reader_test_TESTS} PROPERTIES FIXTURES_REQUIRED facetray_vtk_files)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${fixture_script})
endif()
