#!/usr/bin/env bash
# The player's soak (docs/performance.md, "Soak"): `mien play` under Xvfb for DURATION seconds
# while the script it plays is rewritten every second (the player reloads on every change: a new
# parse, check, speech and schedule each time), with its memory and descriptors sampled every
# few seconds. Not run by CI: it takes an hour by default.
#
#   tests/soak/player_soak.sh [MIEN_BINARY] [DURATION_SECONDS] [OUT_DIR]
#
# OUT_DIR gets samples.csv (sample_process.sh), player.log and summary.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
mien=$(realpath "${1:-$root/build/mien}")
duration=${2:-3600}
out=$(mkdir -p "${3:-$root/build/soak/player}" && cd "${3:-$root/build/soak/player}" && pwd)
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# A display of its own, the first free one from :91.
display=91
while [ -e "/tmp/.X11-unix/X$display" ] || [ -e "/tmp/.X$display-lock" ]; do display=$((display + 1)); done
Xvfb ":$display" -screen 0 1280x800x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$display" ] && break; sleep 0.1; done

# Three versions of a script, written in turn: each a different performance (words, emblems,
# a FACS literal, a span), so every reload replaces the schedule, the speech and the curves.
script="$work/soak.mien"
version() {
  case $(( $1 % 3 )) in
    0) printf 'Hello! {smile} It is so good to see you again, take %d.{/smile}\n' "$1" ;;
    1) printf 'Did you really {surprise 80%%} win the prize? Number %d.\n{1+2+5B+26} Wow.\n' "$1" ;;
    2) printf '{frown} I am not sure about version %d. {/frown}\n{happy} Well, maybe.\n' "$1" ;;
  esac
}
version 0 >"$script"

DISPLAY=":$display" nice -n 10 "$mien" play "$script" >"$out/player.log" 2>&1 &
player=$!
pids+=($player)
"$here/sample_process.sh" "$player" 5 "$out/samples.csv" &
pids+=($!)

# The script rewritten in place once a second, as an editor saving over it would.
end=$(( $(date +%s) + duration ))
i=1
while [ "$(date +%s)" -lt "$end" ]; do
  sleep 1
  if ! kill -0 "$player" 2>/dev/null; then
    echo "player soak: the player exited early (after $i rewrites); see $out/player.log" >&2
    exit 1
  fi
  version "$i" >"$script"
  i=$((i + 1))
done
kill "$player"
wait "$player" 2>/dev/null || true
{
  echo "player soak: $mien play, $duration s, $((i - 1)) rewrites of the script (one a second)"
  "$here/summarise.sh" "$out/samples.csv" 60
} | tee "$out/summary.txt"
