# Every shader is compiled to SPIR-V at build time and embedded in the binary as a
# uint32_t array, so build/facetray runs from anywhere. Lookup by file name:
# facetray::shaders::spirv("march_structured.comp").
file(GLOB_RECURSE FACETRAY_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/comp/*.comp
  ${CMAKE_CURRENT_SOURCE_DIR}/raster/*.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/raster/*.frag)
file(GLOB_RECURSE FACETRAY_SHADER_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.glsl)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/spv)
file(MAKE_DIRECTORY ${gen_dir})
set(spv_headers)
set(registry_includes "")
set(registry_entries "")
foreach(src ${FACETRAY_SHADER_SOURCES})
  get_filename_component(file_name ${src} NAME)
  string(MAKE_C_IDENTIFIER ${file_name} ident)
  set(out ${gen_dir}/${ident}.h)
  add_custom_command(OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}/include
            --quiet --vn spv_${ident} -o ${out} ${src}
    DEPENDS ${src} ${FACETRAY_SHADER_HEADERS}
    COMMENT "SPIR-V ${file_name}" VERBATIM)
  list(APPEND spv_headers ${out})
  string(APPEND registry_includes "#include \"spv/${ident}.h\"\n")
  string(APPEND registry_entries "    {\"${file_name}\", {spv_${ident}, sizeof(spv_${ident}) / sizeof(uint32_t)}},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/registry.cpp.in ${gen_dir}/../registry.cpp @ONLY)
add_library(facetray_shaders STATIC ${gen_dir}/../registry.cpp ${spv_headers})
target_include_directories(facetray_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
