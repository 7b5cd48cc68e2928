# The windowed viewer: GLFW window, Vulkan swapchain, camera interaction, Dear ImGui widgets
# (facetray view).
find_package(glfw3 3.3 REQUIRED)
# Debian's libimgui-dev: a static library with the GLFW and Vulkan backends built in; its
# pkg-config file adds the stb library it needs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB FACETRAY_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(facetray_viewer STATIC ${FACETRAY_VIEWER_SOURCES})
target_include_directories(facetray_viewer PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(facetray_viewer PUBLIC facetray_job glfw PRIVATE PkgConfig::IMGUI Vulkan::Vulkan)
