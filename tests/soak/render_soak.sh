#!/usr/bin/env bash
# The renderer's soak (docs/performance.md, "Soak"): one long `mien render` (scripts/story.mien's
# text said COPIES times over, with its speech, 1280x720 at 30 fps) with the renderer's memory
# and descriptors sampled every 2 s, then a check that it left nothing in the temporary folder.
# Not run by CI.
#
#   tests/soak/render_soak.sh [MIEN_BINARY] [COPIES] [OUT_DIR]
#
# OUT_DIR gets long.mien, long.mp4, samples.csv, render.log and summary.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
mien=$(realpath "${1:-$root/build/mien}")
copies=${2:-12}
out=$(mkdir -p "${3:-$root/build/soak/render}" && cd "${3:-$root/build/soak/render}" && pwd)

# The story's directives once, then its text (comments and directives left out) COPIES times.
script="$out/long.mien"
grep '^@' "$root/scripts/story.mien" >"$script"
for _ in $(seq "$copies"); do
  grep -v '^[@#]' "$root/scripts/story.mien" >>"$script"
  printf '\n' >>"$script"
done
"$mien" check "$script" >/dev/null

# A temporary folder of its own, so that anything the render leaves behind is seen.
export TMPDIR="$out/tmp"
rm -rf "$TMPDIR" && mkdir -p "$TMPDIR"
started=$(date +%s)
nice -n 10 "$mien" render "$script" -o "$out/long.mp4" >"$out/render.log" 2>&1 &
render=$!
"$here/sample_process.sh" "$render" 2 "$out/samples.csv" &
sampler=$!
status=0
wait "$render" || status=$?
wait "$sampler" || true
seconds=$(( $(date +%s) - started ))
left=$(find "$TMPDIR" -mindepth 1 | wc -l)
length=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$out/long.mp4" 2>/dev/null || echo "?")
{
  echo "render soak: $mien render, story.mien x$copies: a ${length} s video in $seconds s, exit $status"
  echo "files left in the temporary folder: $left"
  "$here/summarise.sh" "$out/samples.csv" 20
} | tee "$out/summary.txt"
[ "$status" -eq 0 ] && [ "$left" -eq 0 ]
