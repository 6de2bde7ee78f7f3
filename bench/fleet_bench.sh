#!/usr/bin/env bash
# Fleet throughput (docs/fleet.md): units per minute of `sensornoise fleet` on a
# simulated batch of the mems preset (6 channels) under mpirun with 1 and 2
# ranks of --jobs 1 each, in the same sitting (one process without mpirun).
# Usage: bench/fleet_bench.sh [UNITS] [SAMPLES_PER_CHANNEL] [REPEATS]
# Needs a build with -DSN_MPI=ON (BUILD_DIR, default build) for the MPI rows.
set -euo pipefail
units="${1:-200}"
samples="${2:-1000000}"
repeats="${3:-1}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sn="$root/${BUILD_DIR:-build}/cli/sensornoise"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
duration=$(python3 -c "print($samples / 100.0)")
"$sn" simulate --preset mems --rate 100 --duration "$duration" --fleet "$units" --spread 0.2 --no-truth --quiet \
  -o "$work/units"
mpirun_flags=(--allow-run-as-root --oversubscribe)
run() {  # label, command...
  local label="$1"; shift
  local times=()
  for r in $(seq "$repeats"); do
    rm -rf "$work/out"
    local t0 t1
    t0=$(date +%s.%N)
    "$@" "$work/units" -o "$work/out" --jobs 1 --quiet >/dev/null 2>&1 || true
    t1=$(date +%s.%N)
    times+=("$(python3 -c "print($t1 - $t0)")")
  done
  python3 - "$label" "$units" "${times[@]}" <<'PY'
import statistics, sys
label, units, times = sys.argv[1], int(sys.argv[2]), [float(t) for t in sys.argv[3:]]
m = statistics.median(times)
print(f"{label:28s} {units} units in {m:7.1f} s (median of {len(times)}): {60 * units / m:6.1f} units/min")
PY
}
echo "fleet: $units units x 6 channels x $samples samples (mems preset, 100 Hz)"
if command -v mpirun >/dev/null; then
  run "mpirun -n 1 (1 rank)" mpirun "${mpirun_flags[@]}" -n 1 "$sn" fleet
  run "mpirun -n 2 (2 ranks)" mpirun "${mpirun_flags[@]}" -n 2 "$sn" fleet
else
  run "one process, --jobs 1" "$sn" fleet
fi
