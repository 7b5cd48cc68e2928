# The job: wires a scene to the renderers that fit its data.
file(GLOB FACETRAY_JOB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(facetray_job STATIC ${FACETRAY_JOB_SOURCES})
target_link_libraries(facetray_job PUBLIC facetray_volume facetray_lines facetray_scene facetray_io facetray_io_gltf facetray_tsfsl nlohmann_json::nlohmann_json)
