# Plain C++ (no Vulkan): the grid model, readers, generators and validation.
file(GLOB_RECURSE FACETRAY_MESH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FACETRAY_MESH_SOURCES EXCLUDE REGEX "/(tsfsl|bricks|stats)/")
add_library(facetray_mesh STATIC ${FACETRAY_MESH_SOURCES})
target_include_directories(facetray_mesh PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(facetray_mesh PUBLIC glm::glm PRIVATE ZLIB::ZLIB Threads::Threads)
# The .vtu reader (mesh/vtk) parses XML with Debian's libtinyxml2-dev.
target_link_libraries(facetray_mesh PRIVATE tinyxml2)

# TSFSL and kD-tree bricks, on top of the grid model.
file(GLOB_RECURSE FACETRAY_TSFSL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/tsfsl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bricks/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stats/*.cpp)
if(FACETRAY_TSFSL_SOURCES)
  add_library(facetray_tsfsl STATIC ${FACETRAY_TSFSL_SOURCES})
  target_link_libraries(facetray_tsfsl PUBLIC facetray_mesh)
endif()
