# Vulkan: context and device choice, memory, compute pipelines, timestamps.
file(GLOB FACETRAY_GPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(facetray_gpu STATIC ${FACETRAY_GPU_SOURCES})
target_include_directories(facetray_gpu PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(facetray_gpu PUBLIC Vulkan::Vulkan PRIVATE facetray_shaders)
