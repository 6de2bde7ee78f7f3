#!/usr/bin/env bash
# `sensornoise analyze` (read + OADEV + EDF + Welch + lines) of one 1e8-sample
# channel against allantools' numpy OADEV alone on 1e8 samples already in
# memory, in the same sitting on the same machine, the recording in the page
# cache (read once before). Median of REPEATS runs each; peak RSS from
# /usr/bin/time -v (GNU time) for analyze, ru_maxrss for numpy.
# Usage: bench/analyze_bench.sh [SAMPLES] [REPEATS] [JOBS]
set -euo pipefail
samples="${1:-100000000}"
repeats="${2:-3}"
jobs="${3:-2}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sn="${SN:-$root/${BUILD_DIR:-build}/cli/sensornoise}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/one.yaml" <<'YAML'
sample_rate_hz: 100
channels:
  gyro/x:
    units: rad/s
    white: {density: 1.0e-4}
    bias_instability: {b: 2.0e-5}
    random_walk: {density: 1.0e-6}
YAML
"$sn" simulate --model "$work/one.yaml" --duration "$(python3 -c "print($samples / 100)")" --no-truth --quiet \
  -o "$work/one.h5"
cat "$work/one.h5" > /dev/null  # into the page cache
python3 - "$sn" "$work" "$samples" "$repeats" "$jobs" <<'PY'
import re, statistics, subprocess, sys
sn, work, n, repeats, jobs = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
numpy_child = r"""
import resource, sys, time
import numpy as np
n = int(sys.argv[1])
y = np.random.default_rng(1).standard_normal(n)
t = time.perf_counter()
tau0 = 0.01
x = np.concatenate(([0.0], np.cumsum(y - y.mean()))) * tau0
for k in range(64):
    m = 2 ** k
    if m > n // 4: break
    d = x[2 * m:] - 2.0 * x[m:-m] + x[:-2 * m]
    np.sqrt(np.sum(d * d) / (2.0 * d.size)) / (m * tau0)
print(time.perf_counter() - t, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
"""
def numpy_run():
    out = subprocess.run([sys.executable, "-c", numpy_child, str(n)], check=True, capture_output=True, text=True)
    s, mb = out.stdout.split()
    return float(s), float(mb)
def analyze_run():
    out = subprocess.run(["/usr/bin/time", "-v", sn, "analyze", f"{work}/one.h5", "--jobs", jobs, "--quiet", "--force",
                          "-o", f"{work}/a.json"], check=True, capture_output=True, text=True)
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", out.stderr)
    seconds = int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3))
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", out.stderr).group(1)) / 1024
    return seconds, rss
numpy = [numpy_run() for _ in range(repeats)]
analyze = [analyze_run() for _ in range(repeats)]
ns, nm = statistics.median(r[0] for r in numpy), max(r[1] for r in numpy)
as_, am = statistics.median(r[0] for r in analyze), max(r[1] for r in analyze)
print(f"{n:.0e} samples, median of {repeats}")
print(f"numpy OADEV alone (in memory)         {ns:7.2f} s  peak {nm:6.0f} MB")
print(f"sensornoise analyze --jobs {jobs} (cached) {as_:7.2f} s  peak {am:6.0f} MB  {ns / as_:5.1f}x faster")
PY
