#!/usr/bin/env python3
"""Does the principled inflation give a consistent filter? (docs/robotics.md,
"Inflation"). One command:

    python3 bench/python/inflation_fleet.py --cli build/cli/sensornoise > table.md

A simulated fleet of consumer-MEMS units (`simulate --preset mems --fleet N
--spread S`; truth white + bias instability + random walk, each unit's values
spread around the preset) is characterised unit by unit with `run`. For each
channel, the white + random-walk model a consumer is given (`export --format
json --axis-policy per_axis`, `--inflate none` and `--inflate auto`) is turned
back into a model file and run by `validate` over the unit's own recording:
its bias estimate is compared with the simulated truth (NEES). A channel is
consistent when its NEES mean is at or below the upper end of its chi-square
band (the filter is not over-confident); "NEES >= 0.3" counts the channels
whose filter is not absurdly conservative. The full fitted model's own
verdict (the run's) is listed beside.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def sh(cli, *args):
    subprocess.run([cli, *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def consumer_yaml(export_json, params_path, rate):
    """The model a consumer holds (white + random walk), as a model file."""
    doc = json.loads(export_json)
    lines = [f"recording: {{sample_rate_hz: {rate}}}", "channels:"]
    for ch in doc["channels"]:
        if ch["units_in"] not in ("rad/s", "m/s^2"):
            raise SystemExit(f"{params_path}: channel {ch['name']} in {ch['units_in']}; SI units expected")
        lines.append(f"  {ch['name']}:")
        lines.append(f"    units: {ch['units_in']}")
        lines.append(f"    white: {{density: {ch['noise_density']!r}}}")
        if ch["random_walk"] > 0:
            lines.append(f"    random_walk: {{density: {ch['random_walk']!r}}}")
    return "\n".join(lines) + "\n", {c["name"]: c.get("inflation_applied", 1.0) for c in doc["channels"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default="build/cli/sensornoise")
    ap.add_argument("--units", type=int, default=8)
    ap.add_argument("--spread", type=float, default=0.3)
    ap.add_argument("--duration", type=float, default=3000.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--horizon", default="1:600")
    ap.add_argument("--confidence", default="0.95")
    ap.add_argument("--workdir", default="")
    args = ap.parse_args()
    work = args.workdir or tempfile.mkdtemp(prefix="sn-inflation-")
    fleet = os.path.join(work, "fleet")
    if not os.path.isdir(fleet):
        sh(args.cli, "simulate", "--preset", "mems", "--fleet", str(args.units), "--spread", str(args.spread),
           "--duration", str(args.duration), "--seed", str(args.seed), "-o", fleet)
    rows = []
    for unit in sorted(f for f in os.listdir(fleet) if f.endswith(".h5")):
        rec = os.path.join(fleet, unit)
        out = os.path.join(work, unit[:-3])
        if not os.path.isfile(os.path.join(out, "params.yaml")):
            sh(args.cli, "run", rec, "-o", out, "--quiet", "--force")
        params = os.path.join(out, "params.yaml")
        own = {c["name"]: c for c in json.load(open(os.path.join(out, "results.json")))["channels"]}
        rate = json.load(open(os.path.join(out, "results.json")))["recording"]["signals"][0]["sample_rate_hz"]
        result = {}
        for mode in ("none", "auto"):
            text = subprocess.run([args.cli, "export", params, "--format", "json", "--axis-policy", "per_axis",
                                   "--inflate", mode, "--horizon", args.horizon,
                                   "--inflation-confidence", args.confidence],
                                  check=True, capture_output=True, text=True).stdout
            model, factors = consumer_yaml(text, params, rate)
            path = os.path.join(out, f"consumer-{mode}.yaml")
            with open(path, "w") as f:
                f.write(model)
            vjson = os.path.join(out, f"validation-{mode}.json")
            subprocess.run([args.cli, "validate", rec, "--params", path, "-o", vjson, "--force"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            for ch in json.load(open(vjson))["channels"]:
                t = ch["validation"]["truth"]
                result.setdefault(ch["name"], {})[mode] = (t["nees_mean"], t["nees_low"], t["nees_high"],
                                                           factors[ch["name"]])
        for name, r in result.items():
            verdict = own[name].get("validation", {}).get("verdict", "-")
            rows.append((unit[:-3], name, verdict, r["none"], r["auto"]))
    print(f"# Principled inflation on a simulated mems fleet ({args.units} units, spread {args.spread}, "
          f"{args.duration:g} s, horizons {args.horizon} s, confidence {args.confidence})\n")
    print("| unit | channel | run verdict | NEES none [band] | factor | NEES auto [band] |")
    print("|---|---|---|---|---|---|")
    for unit, name, verdict, none, auto in rows:
        print(f"| {unit} | {name} | {verdict} | {none[0]:.2f} [{none[1]:.2f}, {none[2]:.2f}] | {auto[3]:.2f} | "
              f"{auto[0]:.2f} [{auto[1]:.2f}, {auto[2]:.2f}] |")
    n = len(rows)
    for mode, idx in (("none", 3), ("auto", 4)):
        nees = [r[idx][0] for r in rows]
        ok = sum(1 for r in rows if r[idx][0] <= r[idx][2])
        floor = sum(1 for x in nees if x >= 0.3)
        print(f"\n--inflate {mode}: consistent (NEES <= band top) {ok}/{n} = {100.0 * ok / n:.1f} %; "
              f"NEES >= 0.3 {floor}/{n}; NEES mean median {statistics.median(nees):.2f}, "
              f"min {min(nees):.2f}, max {max(nees):.2f}")
    factors = [r[4][3] for r in rows]
    print(f"factor median {statistics.median(factors):.2f}, min {min(factors):.2f}, max {max(factors):.2f}")
    passing = sum(1 for r in rows if r[2] == "pass")
    print(f"the run's own verdict on the full model: pass {passing}/{n}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
