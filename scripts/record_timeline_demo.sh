#!/usr/bin/env bash
# Records the README's screen recording of authoring in the timeline (issue 15): plain text in
# the player, suggestions accepted as ghost blocks, one rejected, a block dragged to another word,
# Ctrl+S. Runs the player on an X server of its own (Xvfb), drives the pointer with xdotool and
# films the screen with ffmpeg; writes an animated GIF.
#   scripts/record_timeline_demo.sh [BUILD_DIR] [OUT.gif]    (defaults: build, docs/images/timeline-editing.gif)
# The pointer's places come from the words' times as `mien tracks --words` gives them and the
# timeline's layout (time 0 at x 88, 120 pixels a second; lanes: upper face y 575, lower face
# 595, head 635).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/docs/images/timeline-editing.gif}
for tool in Xvfb xdotool ffmpeg; do
  command -v "$tool" >/dev/null || { echo "record_timeline_demo: $tool is not installed" >&2; exit 1; }
done
work=$(mktemp -d)
number_file=$work/display
Xvfb -displayfd 3 -screen 0 1280x720x24 -nolisten tcp 3>"$number_file" >/dev/null 2>&1 &
server=$!
cleanup() {
  kill "${player:-}" "${camera:-}" "$server" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
for _ in $(seq 200); do grep -q . "$number_file" 2>/dev/null && break; sleep 0.05; done
export DISPLAY=:$(head -n1 "$number_file")

printf '@idle off\nAre you really there? I am so glad to see you! No, I never said that.\n' \
  >"$work/plain.mien"
# x of a moment 0.15 s into the first word `$1` (a ghost starts 0.12 s before its word).
word_x() {
  "$build/mien" tracks "$work/plain.mien" --words |
    awk -v w="$1" '$3 == w && !found { printf "%d", 88 + 120 * ($1 + 0.15); found = 1 }'
}
really=$(word_x really) glad=$(word_x glad) see=$(word_x see) no=$(word_x No) never=$(word_x never)
"$build/mien" play "$work/plain.mien" --size 1280x720 >/dev/null 2>&1 &
player=$!
timeout 60 xdotool search --sync --name '^mien - ' >/dev/null
sleep 4  # loaded, speaking, the ghosts drawn

ffmpeg -loglevel error -y -f x11grab -video_size 1280x720 -framerate 12 -draw_mouse 1 \
  -i "$DISPLAY" -t 24 -c:v libx264 -preset ultrafast -qp 0 "$work/screen.mkv" &
camera=$!
sleep 1.5
# A hand's click: rest on the spot for a frame or two, press, let go.
click() { xdotool mousemove "$1" "$2"; sleep 0.5; xdotool click "${3:-1}"; sleep 2; }
click "$really" 575        # accept question brows on "really"
click "$glad" 595          # accept small joy on "glad"
click "$never" 635 3       # reject the second shake, on "never" (right-click)
click "$no" 635            # accept the first shake, on "No"
# Drag the small joy one word later, as a hand drags: pressed, moved in steps, let go.
xdotool mousemove "$glad" 595; sleep 0.6; xdotool mousedown 1; sleep 0.3
for step in 1 2 3 4 5 6; do
  xdotool mousemove $((glad + (see - glad) * step / 6)) 595; sleep 0.12
done
sleep 0.4; xdotool mouseup 1; sleep 2
xdotool search --name '^mien - ' windowfocus --sync
xdotool keydown ctrl+s; sleep 0.8; xdotool keyup ctrl+s
wait "$camera" || true
camera=""

# 960 pixels wide, 8 frames a second, one palette for the whole film.
ffmpeg -loglevel error -y -i "$work/screen.mkv" \
  -vf "fps=8,scale=960:-1:flags=lanczos,split[a][b];[a]palettegen=max_colors=128[p];[b][p]paletteuse=dither=bayer:bayer_scale=4" \
  "$out"
echo "wrote $out ($(du -k "$out" | cut -f1) kB); the script as saved:"
cat "$work/plain.mien"
