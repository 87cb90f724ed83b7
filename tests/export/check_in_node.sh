#!/usr/bin/env bash
# Exports scripts/demo.mien with `mien export` (every frame, and keyed with a tolerance) and
# scripts/greeting.mien, then checks the GLBs with the Khronos glTF-Validator (no error, no
# warning) and loads them with three.js's GLTFLoader in Node against mien's own AU frames
# (load_in_three.mjs). Then the same for an export with a face's own targets: ICT FaceKit as a
# GLB (COMPOSE_ICT writes it from ../shared at test time), `mien export --face` on it, checked
# against `mien tracks --arkit` (load_own_shapes_in_three.mjs); left out, with a message, where
# ../shared has no ICT FaceKit. That export also reads a GLB and writes one in one mien process,
# tinygltf's two uses, which libdraco's copy of tinygltf once broke (src/face/CMakeLists.txt).
# The npm packages (exact versions, package-lock.json) are installed with `npm ci` into
# WORK/node_modules, again only when the lock file changes. Without node or npm the test is
# skipped (exit 77) with a message; CI has both (scripts/setup.sh installs them).
# usage: check_in_node.sh MIEN SOURCE_DIR WORK_DIR [COMPOSE_ICT]
set -euo pipefail
mien=$1
source_dir=$2
work=$3
compose_ict=${4:-}
here="$source_dir/tests/export"

for tool in node npm; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: '$tool' is not installed, so the GLB cannot be checked with the glTF-Validator" \
         "and three.js (Debian: apt-get install nodejs npm; scripts/setup.sh does it)"
    exit 77
  fi
done

mkdir -p "$work"
if ! cmp -s "$here/package-lock.json" "$work/package-lock.json" || [ ! -d "$work/node_modules" ]; then
  cp "$here/package.json" "$here/package-lock.json" "$work/"
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error)
fi
cp "$here/validate_glb.mjs" "$here/three_checks.mjs" "$here/load_in_three.mjs" \
  "$here/load_own_shapes_in_three.mjs" "$work/"

demo="$source_dir/scripts/demo.mien"
fps=30
tolerance=0.002
"$mien" export "$demo" -o "$work/demo.glb" --fps $fps | tee "$work/export.txt"
"$mien" export "$demo" -o "$work/demo-keyed.glb" --fps $fps --tolerance $tolerance --no-audio \
  | tee "$work/export-keyed.txt"
"$mien" tracks "$demo" --fps $fps --csv "$work/demo.csv"
# A script whose first frame already moves (the demo's is neutral, like every last frame).
greeting="$source_dir/scripts/greeting.mien"
"$mien" export "$greeting" -o "$work/greeting.glb" --fps $fps --no-audio
"$mien" tracks "$greeting" --fps $fps --csv "$work/greeting.csv"
targets=$(sed -n 's/.* \([0-9][0-9]*\) morph targets.*/\1/p' "$work/export.txt" | head -1)
[ -n "$targets" ] || { echo "FAIL: mien export did not say how many morph targets it wrote"; exit 1; }
if grep -q "demo.wav" "$work/export.txt"; then
  [ -s "$work/demo.wav" ] || { echo "FAIL: mien export said it wrote demo.wav, which is empty"; exit 1; }
else
  echo "note: no speech (espeak-ng data missing?), so no demo.wav to check"
fi

cd "$work"
node validate_glb.mjs demo.glb demo-keyed.glb greeting.glb
node load_in_three.mjs demo.glb demo.csv $fps "$targets"
node load_in_three.mjs demo-keyed.glb demo.csv $fps "$targets" $tolerance
node load_in_three.mjs greeting.glb greeting.csv $fps "$targets"

# A face with its own shapes.
if [ -z "$compose_ict" ]; then
  echo "note: no COMPOSE_ICT program given, so no export with a face's own targets"
  exit 0
fi
status=0
"$compose_ict" "$source_dir/../shared" "$work/ict.glb" || status=$?
if [ $status -eq 77 ]; then
  echo "note: ../shared has no ICT FaceKit, so no export with a face's own targets"
  exit 0
fi
[ $status -eq 0 ] || exit $status
"$mien" export "$demo" --face "$work/ict.glb" -o "$work/demo-ict.glb" --fps $fps --no-audio \
  | tee "$work/export-ict.txt"
"$mien" tracks "$demo" --fps $fps --arkit "$work/demo-arkit.csv"
own_targets=$(sed -n 's/.* \([0-9][0-9]*\) morph targets.*/\1/p' "$work/export-ict.txt" | head -1)
own_names=$(sed -n 's/.*mapping [a-z]* (\([0-9][0-9]*\) of its.*/\1/p' "$work/export-ict.txt" | head -1)
[ -n "$own_targets" ] && [ -n "$own_names" ] ||
  { echo "FAIL: mien export --face did not say how many targets and own shapes it wrote"; exit 1; }
node validate_glb.mjs demo-ict.glb
node load_own_shapes_in_three.mjs demo-ict.glb ict.glb demo-arkit.csv demo.csv $fps "$own_targets" "$own_names"
