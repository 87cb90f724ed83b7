#!/usr/bin/env bash
# Configures and builds mien with MIEN_BUILD_PLAYER=OFF, then checks that no core source names a
# GL, GLFW or ImGui header and that the resulting binary links none of those libraries.
set -euo pipefail
source_dir=$1
build_dir=$2

cmake -S "$source_dir" -B "$build_dir" -DMIEN_BUILD_PLAYER=OFF -DMIEN_BUILD_TESTS=OFF \
  -DMIEN_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=Debug >/dev/null
cmake --build "$build_dir" -j2 --target mien >/dev/null

fail=0
forbidden='#\s*include\s*[<"](GL/|GLES|GLFW/|imgui|backends/imgui|EGL/|epoxy|glad)'
for part in "$source_dir"/src/*/; do
  name=$(basename "$part")
  case "$name" in render|app) continue ;; esac
  if grep -rEn "$forbidden" "$part" ; then
    echo "error: core part '$name' includes a GL/GLFW/ImGui header (above)"
    fail=1
  fi
done

# Case matters: Ceres brings libglog, which is no GL library.
if readelf -d "$build_dir/mien" | grep -E 'NEEDED.*\[(libGL[.X]|libGLdispatch|libOpenGL|libEGL|libglfw|libimgui)'; then
  echo "error: the player-less mien links a GL/GLFW/ImGui library (above)"
  fail=1
fi
if grep -Eo '\-I[^ ]*(imgui|GLFW)[^ ]*' "$build_dir/compile_commands.json" | head -3 | grep .; then
  echo "error: an include path of the player reaches the player-less build (above)"
  fail=1
fi
[ $fail = 0 ] && echo "core builds and links without the player"
exit $fail
