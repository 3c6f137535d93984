#!/usr/bin/env bash
# cpu_per_cycle.sh [CYCLES] : while a match runs, sample the CPU time (user + system) of every
# parallax_player and sample_player process each second until they have all exited, then print
# each program's mean CPU milliseconds per player per cycle (CYCLES: the match length, 6000).
# Start it right after the match starts, e.g. beside `scripts/batch.sh -n 1 -j 1`.
set -euo pipefail
cycles=${1:-6000}
hz=$(getconf CLK_TCK)
declare -A last name
seen=0
while :; do
  found=0
  for p in $(pgrep -x parallax_player || true) $(pgrep -x sample_player || true); do
    stat=$(cat /proc/$p/stat 2>/dev/null) || continue
    rest=${stat#*) }
    set -- $rest
    # fields after the name: 12th and 13th are utime and stime (clock ticks)
    last[$p]=$(( ${12} + ${13} ))
    name[$p]=$(cat /proc/$p/comm 2>/dev/null || echo "?")
    found=1
  done
  if [ "$found" = 1 ]; then seen=1; elif [ "$seen" = 1 ]; then break; fi
  sleep 1
done
for prog in parallax_player sample_player; do
  n=0; sum=0
  for p in "${!last[@]}"; do
    [ "${name[$p]}" = "$prog" ] || continue
    n=$((n + 1)); sum=$((sum + last[$p]))
  done
  [ "$n" -gt 0 ] || continue
  awk -v s="$sum" -v n="$n" -v hz="$hz" -v c="$cycles" -v prog="$prog" \
    'BEGIN { printf "%s: %d processes, %.3f ms CPU per player per cycle\n", prog, n, s / hz * 1000 / n / c }'
done
