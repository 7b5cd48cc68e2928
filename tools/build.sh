#!/usr/bin/env bash
# Installs what facetray needs from Debian (when something is missing and we may),
# then configures and builds into build/.
# Usage: tools/build.sh [--with-test-tools] [extra cmake args]
#   --with-test-tools  also OpenFOAM and gmsh, whose own tools (gmsh, blockMesh, polyDualMesh,
#                      foamFormatConvert, checkMesh) some tests compare against, and clang with
#                      its libFuzzer and sanitizer runtimes (tools/fuzz.sh, tools/sanitize.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

test_tools=()
if [ "${1:-}" = "--with-test-tools" ]; then
  test_tools=(openfoam gmsh clang libclang-rt-14-dev llvm)
  shift
fi

packages=(
  build-essential cmake pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libglfw3-dev libimgui-dev libopenexr-dev libtinygltf-dev libstb-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libpng-dev zlib1g-dev libtinyxml2-dev
  python3-vtk9 python3-numpy xvfb
  libopenmpi-dev openmpi-bin
  "${test_tools[@]}"
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "facetray needs these Debian packages: ${missing[*]}" >&2
    echo "install them with: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "installing: ${missing[*]}"
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j2
