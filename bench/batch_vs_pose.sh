#!/usr/bin/env bash
# What `mien batch` gains over one `mien pose` per still (docs/performance.md, "Batch"), measured
# where the machine is shared: ROUNDS rounds, each rendering the same STILLS stills (512x512, the
# default head, --supersample 1 for both and the eyes ahead, so that the pictures are the same)
# first with one `mien batch` and then with one `mien pose` per still. The two alternate so that a change of
# load falls on both; the ratio of their times is the figure, the absolute times are the load's.
# Usage: bench/batch_vs_pose.sh [MIEN] [STILLS] [ROUNDS]   (default build/mien 10 3)
set -euo pipefail
mien=${1:-build/mien}
stills=${2:-10}
rounds=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
expressions=(smile anger sadness fear disgust surprise 6+12 1+2+5B+26 4+5+7+23 neutral)
views=(front 3q profile)
{
  echo "expression,view,size,intensity,output"
  for ((i = 0; i < stills; ++i)); do
    echo "${expressions[i % ${#expressions[@]}]},${views[i % ${#views[@]}]},512x512,1,$i.png"
  done
} >"$work/stills.csv"

seconds() { date +%s.%N; }
cpu_of() { awk '{print $1 + $2}' "$1"; }  # user + system seconds from /usr/bin/time -f
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
batch_wall=0 batch_cpu=0 pose_wall=0 pose_cpu=0
for ((r = 1; r <= rounds; ++r)); do
  rm -rf "$work/out" && mkdir "$work/out"
  start=$(seconds)
  /usr/bin/time -f '%U %S' -o "$work/cpu" "$mien" batch "$work/stills.csv" --out "$work/out" \
    --supersample 1 >/dev/null
  wall=$(echo "$(seconds) - $start" | bc -l)
  batch_wall=$(echo "$batch_wall + $wall" | bc -l)
  batch_cpu=$(echo "$batch_cpu + $(cpu_of "$work/cpu")" | bc -l)
  rm -rf "$work/out" && mkdir "$work/out"
  start=$(seconds)
  cpu=0
  for ((i = 0; i < stills; ++i)); do
    /usr/bin/time -f '%U %S' -o "$work/cpu" "$mien" pose "${expressions[i % ${#expressions[@]}]}" \
      --view "${views[i % ${#views[@]}]}" --size 512x512 --supersample 1 --gaze ahead \
      -o "$work/out/$i.png" \
      >/dev/null
    cpu=$(echo "$cpu + $(cpu_of "$work/cpu")" | bc -l)
  done
  wall2=$(echo "$(seconds) - $start" | bc -l)
  pose_wall=$(echo "$pose_wall + $wall2" | bc -l)
  pose_cpu=$(echo "$pose_cpu + $cpu" | bc -l)
  printf 'round %d: batch %.1f s, %d poses %.1f s (load %s)\n' "$r" "$wall" "$stills" "$wall2" \
    "$(cut -d' ' -f1 /proc/loadavg)"
done
echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
total=$((stills * rounds))
printf 'batch: %d stills in %.1f s (%.2f s a still, %.1f s CPU)\n' "$total" "$batch_wall" \
  "$(echo "$batch_wall / $total" | bc -l)" "$batch_cpu"
printf 'pose:  %d stills in %.1f s (%.2f s a still, %.1f s CPU)\n' "$total" "$pose_wall" \
  "$(echo "$pose_wall / $total" | bc -l)" "$pose_cpu"
printf 'batch is %.2fx faster by the clock, %.2fx by CPU time\n' \
  "$(echo "$pose_wall / $batch_wall" | bc -l)" "$(echo "$pose_cpu / $batch_cpu" | bc -l)"
