#!/usr/bin/env bash
# Installs, with apt-get, every Debian 12 package mien needs to build, test and run, and nothing
# that is already there. Safe to run again and again.
set -euo pipefail

packages=(
  # build
  cmake g++ make pkg-config clang-format git
  # libraries
  libglfw3-dev libglm-dev libimgui-dev libasound2-dev libeigen3-dev libceres-dev tao-pegtl-dev libassimp-dev
  libespeak-ng-dev espeak-ng-data libegl-dev libgl-dev libgles-dev
  libstb-dev  # PNG writing and reading for the renderer (stb_image_write, stb_image)
  libtinygltf-dev  # glTF binaries for `mien export` (src/export/glb_file.cpp)
  nlohmann-json3-dev  # tinygltf's JSON, compiled into mien (src/face/tinygltf_implementation.cpp)
  # tests and benchmarks
  googletest libgtest-dev libbenchmark-dev
  # run time: offscreen GL, video, a display for the player tests, real models for the tests
  libegl-mesa0 libgl1-mesa-dri ffmpeg xvfb xauth assimp-testmodels
  xdotool x11-utils  # the player driven by real clicks and keys in its tests (xdpyinfo)
  # `mien batch` across processes and machines in its tests: GNU parallel, and a single-node
  # Slurm (slurmctld, slurmd, munge) that tests/cli/batch_slurm.sh starts and stops itself
  parallel slurm-wlm munge
  # the fuzz targets (tests/fuzz): clang with libFuzzer and the sanitizer runtimes
  clang-14 libclang-rt-14-dev
  llvm-14  # llvm-symbolizer: the sanitizers' stack traces with files and lines (scripts/dev)
)

# Node.js checks the exported GLBs (tests/export: glTF-Validator, three.js); Debian's, unless the
# machine already has a node and npm of its own.
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: every package mien needs is installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
