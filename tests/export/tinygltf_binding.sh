#!/usr/bin/env bash
# tinygltf against libdraco's copy of it (src/face/tinygltf_implementation.cpp says why), checked
# on the mien program: Assimp pulls in libdraco, which exports another tinygltf version's symbols,
# and a GLB read through those corrupts the stack.
#  1. One process reads a GLB and writes one (`mien export --face A.glb -o B.glb`: tinygltf's two
#     uses), with every symbol bound at start (LD_BIND_NOW) and the dynamic linker's bindings
#     logged: no tinygltf symbol of mien's may be bound to libdraco; with tinygltf compiled into
#     mien (HIDDEN=ON, the build's default), none to any library and none of mien's exported.
#  2. With HIDDEN=ON, the same under the worst library order, libdraco preloaded before all
#     others: the same GLB, byte for byte, and the same `mien face info`. (mien built on Debian's
#     shared libtinygltf aborts there: "free(): invalid pointer".)
# usage: tinygltf_binding.sh MIEN SOURCE_DIR WORK_DIR HIDDEN
set -euo pipefail
mien=$1
source_dir=$2
work=$3
hidden=$4
script="$source_dir/scripts/greeting.mien"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$mien" export "$script" -o written.glb --no-audio >/dev/null
LD_BIND_NOW=1 LD_DEBUG=bindings LD_DEBUG_OUTPUT="$work/ld" \
  "$mien" export "$script" --face written.glb -o again.glb --no-audio > export.txt 2>&1 ||
  { cat export.txt; fail "mien export --face written.glb failed"; }
cat ld.* > bindings.txt
mien_real=$(readlink -f "$mien")
# "binding file REFERRER [0] to DEFINER [0]: normal symbol `NAME'", for tinygltf's names.
grep -F "8tinygltf" bindings.txt > tinygltf_bindings.txt || true
echo "$(wc -l < bindings.txt) bindings logged, $(wc -l < tinygltf_bindings.txt) of tinygltf symbols"
to_draco=$(grep -F "binding file $mien_real [0] to" tinygltf_bindings.txt | grep -c "libdraco" || true)
[ "$to_draco" -eq 0 ] || fail "$to_draco of mien's tinygltf calls are bound to libdraco's copy"
if [ "$hidden" = ON ]; then
  ours=$(grep -F -c "$mien_real" tinygltf_bindings.txt || true)
  [ "$ours" -eq 0 ] ||
    fail "$ours tinygltf symbols bound at run time from or to mien (compiled in, there should be none):" \
         "$(grep -F "$mien_real" tinygltf_bindings.txt | head -3)"
  exported=$(nm -D --defined-only "$mien_real" | grep -c "8tinygltf" || true)
  [ "$exported" -eq 0 ] || fail "mien exports $exported tinygltf symbols"
fi
"$mien" face info written.glb > written.txt 2>&1
"$mien" face info again.glb > again.txt 2>&1
shapes=$(grep -o "the [0-9]* shapes" again.txt || true)
[ -n "$shapes" ] && [ "$shapes" = "$(grep -o "the [0-9]* shapes" written.txt || true)" ] ||
  fail "the GLB written after reading one has other shapes than it ('$shapes')"

if [ "$hidden" = ON ]; then
  draco=$(ldd "$mien_real" | sed -n 's/.*libdraco[^ ]* => \([^ ]*\) .*/\1/p' | head -1)
  if [ -z "$draco" ]; then
    echo "note: mien does not load libdraco (an Assimp without draco), no worst order to try"
  else
    LD_PRELOAD="$draco" "$mien" export "$script" --face written.glb -o preloaded.glb --no-audio \
      > preloaded-export.txt 2>&1 || { cat preloaded-export.txt; fail "with $draco preloaded, mien export --face failed"; }
    cmp -s again.glb preloaded.glb || fail "with $draco preloaded, the GLB differs"
    LD_PRELOAD="$draco" "$mien" face info written.glb > preloaded.txt 2>&1 ||
      { tail -3 preloaded.txt; fail "with $draco preloaded, mien face info failed"; }
    cmp -s written.txt preloaded.txt || fail "with $draco preloaded, mien face info says otherwise"
    [ $failures -ne 0 ] || echo "with $draco preloaded: the same GLB and the same face info"
  fi
else
  echo "note: tinygltf is Debian's shared library (no nlohmann-json3-dev): only the link order" \
       "keeps libdraco's copy away, so the preloaded run is left out (it would abort)"
fi
if [ $failures -eq 0 ]; then
  [ "$hidden" = ON ] && echo "ok: mien's tinygltf is its own, compiled in and hidden" ||
    echo "ok: mien's tinygltf calls reach Debian's libtinygltf, not libdraco"
fi
exit $((failures > 0))
