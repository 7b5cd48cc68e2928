# Files on disk: images (PNG, EXR), atomic writes, glTF export.
add_library(facetray_io STATIC atomic_file.cpp image_file.cpp)
target_include_directories(facetray_io PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(facetray_io PRIVATE OpenEXR::OpenEXR PNG::PNG)

# Mesh boundary export to glTF (tinygltf); kept apart so image I/O needs no mesh code.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gltf_export.cpp)
  find_package(TinyGLTF REQUIRED)  # Debian's libtinygltf-dev: the implementation as a shared library
  add_library(facetray_io_gltf STATIC gltf_export.cpp gltf_import.cpp)
  target_link_libraries(facetray_io_gltf PUBLIC facetray_mesh PRIVATE facetray_io TinyGLTF::TinyGLTF)
endif()
