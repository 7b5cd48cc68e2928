include(GoogleTest)

# facetray_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2)
# Every test binary runs with the lavapipe ICD and validation layers (see tests/support).
function(facetray_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FACETRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FACETRAY_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    FACETRAY_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  gtest_discover_tests(${name}
    PROPERTIES ENVIRONMENT "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;XDG_RUNTIME_DIR=/tmp;FACETRAY_VALIDATION=1"
    DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB FACETRAY_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${FACETRAY_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
