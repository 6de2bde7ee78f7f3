#!/usr/bin/env bash
# Times `sensornoise import` on the make_imu_bags inputs: REPS runs each,
# wall time and peak RSS from /usr/bin/time -v; prints one line per run:
#   MODE FILE RUN WALL_S MAXRSS_KB CPU_S (user + system)
# Usage: bench/bag_import_bench.sh SENSORNOISE REPS MODE FILE...
#   MODE: import (-o out.h5 --force; CSV inputs get --units rad/s) or list (--list)
set -euo pipefail
sn=$1; reps=$2; mode=$3; shift 3
for f in "$@"; do
  for ((r = 1; r <= reps; r++)); do
    if [[ $mode == list ]]; then args=("$f" --list)
    elif [[ $f == *.csv ]]; then args=("$f" --units rad/s -o out.h5 --force)
    else args=("$f" -o out.h5 --force); fi
    /usr/bin/time -v "$sn" import "${args[@]}" > /dev/null 2> time.log || { cat time.log; exit 1; }
    wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]; print s}' time.log)
    rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' time.log)
    cpu=$(awk -F': ' '/User time|System time/ {s += $2} END {print s}' time.log)
    echo "$mode $f $r $wall $rss $cpu"
  done
done
