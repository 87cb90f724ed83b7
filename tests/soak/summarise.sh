#!/usr/bin/env bash
# Prints what a soak's samples (sample_process.sh's CSV) say: memory and descriptors at the
# start (the first sample after WARMUP seconds, once the first loads are done), at the end, and
# their extremes over the rest of the run.
#
#   summarise.sh SAMPLES.csv [WARMUP_SECONDS]
set -euo pipefail
awk -F, -v warmup="${2:-60}" '
  NR == 1 { next }
  { last_t = $1; last_rss = $2; last_fd = $4; last_th = $5; n++ }
  $1 >= warmup && !started { started = 1; t0 = $1; rss0 = $2; fd0 = $4; min = $2; max = $2;
                             fdmin = $4; fdmax = $4 }
  started { if ($2 < min) min = $2; if ($2 > max) max = $2;
            if ($4 < fdmin) fdmin = $4; if ($4 > fdmax) fdmax = $4 }
  END {
    if (!started) { print "no sample after the warm-up"; exit 1 }
    printf "samples %d over %d s\n", n, last_t
    printf "RSS at %d s: %.1f MiB; at the end (%d s): %.1f MiB; change %+.1f MiB; range %.1f-%.1f MiB\n",
           t0, rss0 / 1024, last_t, last_rss / 1024, (last_rss - rss0) / 1024, min / 1024, max / 1024
    printf "descriptors at %d s: %d; at the end: %d; range %d-%d; threads at the end: %d\n",
           t0, fd0, last_fd, fdmin, fdmax, last_th
  }' "$1"
