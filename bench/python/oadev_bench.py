#!/usr/bin/env python3
"""sensornoise.oadev against allantools' overlapping-ADEV algorithm written in
numpy, in one run on the same machine (issue: Python at C++ speed).

Each measurement runs in a fresh interpreter so its peak RSS is its own:
the white-noise input is made first (float64, C order), the RSS is read, the
estimator runs, and the peak RSS (ru_maxrss) minus that baseline is the memory
the call added. Wall time is the median of --repeats runs.

    PYTHONPATH=build/python python3 bench/python/oadev_bench.py --sizes 1e7 1e8
"""
import argparse
import json
import statistics
import subprocess
import sys

CHILD = r"""
import json, resource, sys, time
import numpy as np
method, n, threads = sys.argv[1], int(float(sys.argv[2])), int(sys.argv[3])
rng = np.random.default_rng(1)
y = rng.standard_normal(n)
def rss_kb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
rate = 100.0
m = [2 ** k for k in range(64) if 2 ** k <= n // 4]

def numpy_oadev(y, rate, m):
    # allantools.oadev: phase from frequency by cumulative sum, then for each m
    # the overlapping second differences of the phase (NIST SP 1065 eq. 11).
    tau0 = 1.0 / rate
    x = np.concatenate(([0.0], np.cumsum(y - y.mean()))) * tau0
    out = []
    for mj in m:
        d = x[2 * mj:] - 2.0 * x[mj:-mj] + x[:-2 * mj]
        out.append(np.sqrt(np.sum(d * d) / (2.0 * d.size)) / (mj * tau0))
    return np.array(out)

if method != "numpy":
    import sensornoise as sn  # loaded before the clock starts, as in a session
base = rss_kb()
t = time.perf_counter()
if method == "numpy":
    dev = numpy_oadev(y, rate, m)
else:
    dev = sn.oadev(y, rate, threads=threads, low_memory=(method == "sensornoise")).dev
seconds = time.perf_counter() - t
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(json.dumps({"seconds": seconds, "added_mb": (peak - base) / 1024.0, "input_mb": y.nbytes / 2**20,
                  "dev0": float(dev[0]), "taus": len(dev)}))
"""


def measure(method, n, threads, repeats):
    runs = []
    for _ in range(repeats):
        out = subprocess.run([sys.executable, "-c", CHILD, method, str(n), str(threads)], check=True,
                             capture_output=True, text=True)
        runs.append(json.loads(out.stdout))
    return {"seconds": statistics.median(r["seconds"] for r in runs),
            "added_mb": max(r["added_mb"] for r in runs), "input_mb": runs[0]["input_mb"],
            "dev0": runs[0]["dev0"], "taus": runs[0]["taus"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", nargs="+", default=["1e7", "1e8"])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 0],
                        help="sensornoise threads= values to measure (0: all cores, the default)")
    args = parser.parse_args()
    print(f"{'n':>8} {'method':<32} {'median s':>9} {'added MB':>9} {'input MB':>9} {'speed-up':>9}")
    for size in args.sizes:
        n = int(float(size))
        ref = measure("numpy", n, 1, args.repeats)
        runs = [("numpy", 1)] + [(method, t) for method in ("sensornoise", "sensornoise-buffered") for t in args.threads]
        for method, threads in runs:
            r = ref if method == "numpy" else measure(method, n, threads, args.repeats)
            if abs(r["dev0"] - ref["dev0"]) > 1e-9 * ref["dev0"] or r["taus"] != ref["taus"]:
                raise SystemExit(f"{method}: the deviations differ from numpy's ({r['dev0']} vs {ref['dev0']})")
            label = method if method == "numpy" else f"{method} threads={threads}"
            label = label.replace("sensornoise ", "sensornoise low_memory ")
            print(f"{n:>8.0e} {label:<32} {r['seconds']:>9.3f} {r['added_mb']:>9.0f} {r['input_mb']:>9.0f} "
                  f"{ref['seconds'] / r['seconds']:>8.1f}x", flush=True)


if __name__ == "__main__":
    main()
