#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer into
# build-sanitize/ and runs it: every test that needs no GPU (readers, generators, TSFSL,
# bricks, the CPU references, scenes, atomic output, the fuzz corpus replays) and the GPU
# tests of the Vulkan context, the frame graph and the ray-setup pass on lavapipe. Any
# sanitizer report fails.
# Usage: tools/sanitize.sh [--all]   (--all: every test, lavapipe passes included; slow)
set -euo pipefail
cd "$(dirname "$0")/.."

targets=(mesh_tests cell_builder_test vtk_reader_test tsfsl_test tetrahedron_table_test bricks_test statistics_test real_meshes_test
         gltf_export_test gltf_import_test scene_camera_test scene_transfer_function_test volume_sources_test
         volume_reference_marcher_test unstructured_cell_test unstructured_reference_test ray_setup_reference_test
         atomic_file_test deep_nesting_test fuzz_openfoam_replay fuzz_vtu_replay fuzz_legacy_vtk_replay fuzz_nrrd_replay
         fuzz_scene_replay fuzz_csv_replay gpu_tests graph_tests ray_setup_pass_test)
# Tests of targets not built here show up as <target>_NOT_BUILT: they are left out. The
# traversal pass tests, built by an earlier --all, report unattributed leaks at exit
# (docs/reliability.md): only --all runs them.
exclude="_NOT_BUILT|^TraversalPass\\."
if [ "${1:-}" = "--all" ]; then
  targets=(all)
  exclude="^$"
fi

cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACETRAY_SANITIZE=ON > /dev/null
cmake --build build-sanitize -j2 --target "${targets[@]}"

# Leaks count as errors too; lavapipe's LLVM keeps some compiled code until exit, which LSan
# would report, so the suppressions file names those libraries.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The tests that make a Vulkan device. LeakSanitizer names a leaking library only while it is
# loaded; lavapipe (Mesa 22.3.6-1+deb12u2) leaks an allocation that is reported after the
# Vulkan loader has unloaded the driver, as "<unknown module>", which no suppression matches.
# Preloaded (after the ASan runtime, which must come first) the driver stays loaded and
# lsan.supp applies to it. Only these tests get the preload: others start programs (gmsh,
# OpenFOAM, Python) that are not built with ASan and would have their own leaks reported.
gpu_tests='^(FrameGraphExecute|ContextTest|ContextErrors|RaySetupPass|Meshes/RaySetupPassMeshes)\.'
ctest --test-dir build-sanitize --output-on-failure -j2 -E "$exclude|$gpu_tests"
lavapipe_icd=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:FILEPATH=//p' build-sanitize/CMakeCache.txt)
lavapipe=$(sed -n 's/.*"library_path": *"\([^"]*\)".*/\1/p' "$lavapipe_icd")
LD_PRELOAD="$("$compiler" -print-file-name=libasan.so) $lavapipe" \
  ctest --test-dir build-sanitize --output-on-failure -j2 -R "$gpu_tests" -E "$exclude"
