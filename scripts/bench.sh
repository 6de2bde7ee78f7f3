#!/usr/bin/env bash
# End-to-end timings of the real commands on long recordings, median of RUNS
# runs, with peak memory (GNU time's maximum resident set size), then the
# Google Benchmark targets. Needs a Release build in BUILD_DIR (default build).
#   scripts/bench.sh [WORKDIR]      (default /tmp/sn-bench; needs ~10 GB free)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/${BUILD_DIR:-build}/cli/sensornoise"
work="${1:-/tmp/sn-bench}"
runs="${RUNS:-3}"
mkdir -p "$work"
command -v /usr/bin/time >/dev/null || { echo "bench: needs GNU time (apt-get install time)" >&2; exit 2; }

# median_of LABEL CMD...: runs CMD $runs times, prints the median wall time and the peak RSS.
median_of() {
  local label="$1"; shift
  local times=() rss=()
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" >/dev/null
    read -r t m <"$work/time.txt"
    times+=("$t"); rss+=("$m")
  done
  local med
  med=$(printf '%s\n' "${times[@]}" | sort -g | sed -n "$(( (runs + 1) / 2 ))p")
  local peak
  peak=$(printf '%s\n' "${rss[@]}" | sort -g | tail -1)
  printf '%-55s median %7.2f s over %d runs (%s)  peak RSS %6.0f MB\n' "$label" "$med" "$runs" "${times[*]}" "$((peak / 1024))"
}

rec="$work/table1_1e6s.h5"
median_of "simulate table1 1e6 s (1e8 x 3 samples, 2.4 GB)" \
  "$bin" simulate --preset table1 --duration 1000000 --force --quiet -o "$rec"
cat "$rec" >/dev/null  # warm page cache
median_of "info (reads all 3 channels of 1e8)" "$bin" info "$rec"
median_of "analyze all 3 channels (oadev octave, Welch, lines)" \
  "$bin" analyze "$rec" --force --quiet -o "$work/analysis.json"

# six channels of 1e8 samples (MEMS preset: gyro + accel, white + bias instability
# + random walk), the whole run with 2 threads (the budget --max-memory 2 holds one channel at a time).
six="$work/mems_1e6s.h5"
[ -f "$six" ] || "$bin" simulate --preset mems --duration 1000000 --no-truth --seed 3 --force --quiet -o "$six"
cat "$six" >/dev/null  # warm page cache
median_of "run 6 channels of 1e8 (--jobs 2, --max-memory 2)" \
  "$bin" run "$six" --jobs 2 --force --quiet -o "$work/run6"
median_of "run --demo (Table 1, 2e5 s at 100 Hz, 3 axes)" \
  "$bin" run --demo --force --quiet -o "$work/demo"

csv="$work/log.csv"
if [ ! -f "$csv" ]; then
  "$bin" simulate --preset table1 --duration 100000 --force --quiet -o "$work/small.h5"
  python3 - "$csv" <<'PY'
import random, sys
random.seed(1)
with open(sys.argv[1], "w") as f:
    f.write("time,gx,gy,gz\n")
    for i in range(10_000_000):
        f.write(f"{i*0.01:.2f},{random.gauss(0,0.1):.6e},{random.gauss(0,0.1):.6e},{random.gauss(0,0.1):.6e}\n")
PY
fi
median_of "import CSV $(du -h "$csv" | cut -f1) (1e7 rows x 4 columns)" \
  "$bin" import "$csv" --units rad/s --force -o "$work/imported.h5"

for b in "$root/${BUILD_DIR:-build}"/bench/sn_*_bench; do
  echo "== $(basename "$b")"
  "$b" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "median|^BM" || true
done
