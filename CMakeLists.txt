cmake_minimum_required(VERSION 3.25)
project(facetray VERSION 0.1 LANGUAGES CXX C)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)
# Vulkan structs are initialised as `VkXxxInfo info{VK_STRUCTURE_TYPE_XXX};` (the rest zeroed),
# which -Wextra would flag on every struct.
add_compile_options(-Wno-missing-field-initializers)

option(FACETRAY_BUILD_TESTS "Build the test suite" ON)
# Separate configurations for hostile input (docs/reliability.md, tools/sanitize.sh, tools/fuzz.sh).
option(FACETRAY_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FACETRAY_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(FACETRAY_SANITIZE OR FACETRAY_FUZZ)
  # Undefined behaviour aborts, so a test or fuzz run cannot report it and carry on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FACETRAY_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
# Rendering one mesh on several processes with mpirun (engine/parallel, docs/architecture.md):
# on when MPI (Debian's OpenMPI) is found; without it `render` runs in one process as ever.
find_package(MPI QUIET COMPONENTS CXX)
option(FACETRAY_MPI "Build rendering on several processes (mpirun -np K facetray render)" ${MPI_CXX_FOUND})
if(FACETRAY_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
endif()

add_subdirectory(shaders)
add_subdirectory(engine)
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()

if(FACETRAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(FACETRAY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
