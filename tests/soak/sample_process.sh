#!/usr/bin/env bash
# Samples a process's resident memory and open descriptors from /proc every INTERVAL seconds
# until it exits, one CSV row per sample: seconds since start, VmRSS (KiB), VmHWM (KiB), open
# file descriptors, threads. Used by the soaks in this folder (docs/performance.md, "Soak").
#
#   sample_process.sh PID INTERVAL OUT.csv
set -euo pipefail
pid=$1 interval=$2 out=$3
start=$(date +%s)
echo "seconds,rss_kib,hwm_kib,fds,threads" >"$out"
while [ -d "/proc/$pid" ]; do
  status=$(cat "/proc/$pid/status" 2>/dev/null) || break
  rss=$(awk '/^VmRSS:/ {print $2}' <<<"$status")
  hwm=$(awk '/^VmHWM:/ {print $2}' <<<"$status")
  threads=$(awk '/^Threads:/ {print $2}' <<<"$status")
  fds=$(ls "/proc/$pid/fd" 2>/dev/null | wc -l)
  [ -n "$rss" ] && echo "$(( $(date +%s) - start )),$rss,$hwm,$fds,$threads" >>"$out"
  sleep "$interval"
done
