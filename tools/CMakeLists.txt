# The facetray command line: one file per verb.
file(GLOB FACETRAY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(facetray ${FACETRAY_CLI_SOURCES})
target_link_libraries(facetray PRIVATE facetray_job facetray_viewer facetray_io_gltf CLI11::CLI11 nlohmann_json::nlohmann_json)
# build/facetray, as the README and DESIGN.md name it.
target_include_directories(facetray PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(facetray PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(FACETRAY_MPI)
  target_link_libraries(facetray PRIVATE facetray_parallel)
  target_compile_definitions(facetray PRIVATE FACETRAY_MPI=1)
endif()
