#!/usr/bin/env bash
# The week-long recording through `run` in bounded memory (docs/streaming.md):
# 1.2e9 samples x 3 channels at 2 kHz (table1 gyro, 29 GB of float64), larger
# than this machine's page cache can hold, so every pass reads from the disk.
# Measures, in one sitting: one plain sequential read of the file (the cold-read
# baseline), then `run` with --max-memory 2: wall time, peak RSS, and where the
# time goes (results.json timings). Usage: bench/streaming_bench.sh [DIR] [SAMPLES]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SN="${SN:-$root/build/cli/sensornoise}"
dir="${1:-/tmp/sn-streaming-bench}"
samples="${2:-1200000000}"
rate=2000
mkdir -p "$dir"
rec="$dir/week.h5"
duration=$(python3 -c "print($samples / $rate)")
if [ ! -f "$rec" ]; then
  echo "bench: simulating $samples samples x 3 channels at $rate Hz into $rec"
  /usr/bin/time -f "simulate: %e s wall, %M kB peak RSS" "$SN" simulate --preset table1 --duration "$duration" \
    --rate "$rate" --no-truth --quiet -o "$rec"
fi
ls -la "$rec"
echo "bench: plain sequential read of the file (dd, 16 MiB blocks)"
/usr/bin/time -f "read: %e s wall" dd if="$rec" of=/dev/null bs=16M status=none
echo "bench: run --max-memory 2"
rm -rf "$dir/out"
/usr/bin/time -f "run: %e s wall, %M kB peak RSS" "$SN" run "$rec" --max-memory 2 --quiet -o "$dir/out"
python3 - "$dir/out/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
p = r["provenance"]
print("streamed plan:", p["options"].get("streamed"))
t = p["timings_s"]
for name, c in t.get("channels", {}).items():
    print(f"  {name}: analysis pass {c['analysis']:.1f} s, fit {c['fit']:.2f} s, validation pass {c['validation']:.1f} s")
print(f"  total before the report: {t['total_before_report']:.1f} s")
for c in r["channels"]:
    a = c["allan"][0] if isinstance(c["allan"], list) else c["allan"]
    print(f"  {c['name']}: {len(a['m'])} taus up to {a['tau_s'][-1]:.4g} s; verdict {c['validation'].get('verdict')}")
PY
