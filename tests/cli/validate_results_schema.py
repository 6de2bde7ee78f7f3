"""Runs sensornoise on simulated recordings (a gyro-only demo and a gyro + accel
MEMS unit) and validates each results.json against docs/results.schema.json,
plus what a schema cannot say: fit.model_adev and fit.quality.* have one value
per tau of allan.tau_s. Exit 0 pass, 1 fail, 77 skipped (no jsonschema)."""
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("skipped: the Python module jsonschema is not installed (Debian: python3-jsonschema)")
    sys.exit(77)

exe, schema_path = sys.argv[1], sys.argv[2]
schema = json.load(open(schema_path))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failures = 0
with tempfile.TemporaryDirectory() as tmp:
    rec = os.path.join(tmp, "mems.h5")
    runs = [
        [exe, "run", "--demo", "--demo-duration", "4000", "--quiet", "-o", os.path.join(tmp, "demo")],
        [exe, "simulate", "--preset", "mems", "--duration", "2000", "--rate", "100", "--seed", "4", "-o", rec],
        [exe, "run", rec, "--quiet", "-o", os.path.join(tmp, "mems")],
    ]
    for cmd in runs:
        r = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True)
        if r.returncode != 0:
            print("FAIL:", " ".join(cmd), "exit", r.returncode, r.stderr.strip())
            sys.exit(1)
    for out in ("demo", "mems"):
        results = json.load(open(os.path.join(tmp, out, "results.json")))
        for error in validator.iter_errors(results):
            failures += 1
            print("FAIL %s: %s at %s" % (out, error.message, "/".join(str(p) for p in error.absolute_path)))
        for c in results["channels"]:
            n = len(c["allan"]["tau_s"])
            for key in ("model_adev",):
                if len(c["fit"][key]) != n:
                    failures += 1
                    print("FAIL %s %s: fit.%s has %d values for %d taus" % (out, c["name"], key, len(c["fit"][key]), n))
            for key in ("ratio", "accept_low", "accept_high", "inside"):
                if len(c["fit"]["quality"][key]) != n:
                    failures += 1
                    print("FAIL %s %s: fit.quality.%s has %d values for %d taus" % (out, c["name"], key,
                                                                                   len(c["fit"]["quality"][key]), n))
        print("%s: %d channels checked" % (out, len(results["channels"])))
print("%d passed, %d failed" % (1 if failures == 0 else 0, 1 if failures else 0))
sys.exit(1 if failures else 0)
