#!/usr/bin/env python3
"""Monte-Carlo study of the fit against the Cramér-Rao bound, and of the model
selection (docs/theory.md, "Precision and record length"). Fixed seeds; one
command:

    PYTHONPATH=build/python python3 bench/python/crb_study.py --jobs 2 > table.md

For each case the truth is simulated (sensornoise.simulate, seeds 1..S) and
fitted with the TRUE structure as a user would (sensornoise.fit: Allan fit, PSD
check, likelihood refinement where the pipeline applies it). Per parameter:

  RMSE/CRB   root-mean-square relative error over the bound's relative size,
             the bound computed at the truth for the record (sensornoise.plan);
             "log" the same for ln(estimate / truth)
  se/sd      mean reported standard error over the spread of the estimates
  cover      share of the 95 % intervals (log-scale, ln est +/- 1.96 se/est)
             that contain the truth
  CRB        the bound at the truth, relative; > 30 %: not determined

Then model="auto" on the first A seeds: the share that picks the true
structure and, for the weakly determined cases, the share whose ADEV stays
within 10 % of the true ADEV at every octave tau up to L/4; and on 3 h of white
noise alone, the share that invents a random walk or a rate ramp.
"""
import argparse
import math
import multiprocessing
import sys

import numpy as np

import sensornoise as sn

RATE = 100.0
HOUR = 3600.0


def model(units="rad/s", white=None, gms=(), rw=None, q=None, b=None):
    ch = {"units": units}
    if q is not None:
        ch["quantization"] = {"q": q}
    if b is not None:
        ch["bias_instability"] = {"b": b}
    if white is not None:
        ch["white"] = {"density": white}
    if gms:
        ch["gauss_markov"] = [{"sigma": s, "tau_c_s": t} for s, t in gms]
    if rw is not None:
        ch["random_walk"] = {"density": rw}
    return {"sample_rate_hz": RATE, "channels": {"gyro/x": ch}}


# N = 1e-3; a random walk whose Allan line crosses the white one at 1000 s:
# K^2 tau / 3 = N^2 / tau at tau = 1000 s.
K_1000 = math.sqrt(3.0) * 1e-3 / 1000.0
# The new user's consumer MEMS gyroscope in deg/s: white, three Gauss-Markov
# terms a decade and more apart, and a random walk.
USER = dict(units="deg/s", white=0.014, gms=((0.01, 1.0), (0.003, 30.0), (0.0012, 600.0)), rw=2e-5)

CASES = {
    "A": (model(white=1e-3, gms=((3e-4, 100.0),)), 2e4, "white+gm"),
    "B": (model(white=1e-3, gms=((3e-4, 100.0),)), 2e3, "white+gm"),
    "C": (model(white=1e-3, gms=((1e-4, 50.0),), rw=K_1000), 3 * HOUR, "white+gm+random_walk"),
    "D": (model(white=1e-3, rw=K_1000), 3 * HOUR, "white+random_walk"),
    "U3": (model(**USER), 3 * HOUR, "white+gm+gm+gm+random_walk"),
    "U24": (model(**USER), 24 * HOUR, "white+gm+gm+gm+random_walk"),
    "W": (model(white=1e-3), 3 * HOUR, "white"),
    # Held out from the tuning of the selection: the composite cases of
    # tests/fitters/noise_fit_test.cc and bench/fit_bench.cc (selection only).
    "H1": (model(white=1e-3, gms=((5e-4, 10.0),), rw=2e-5), 2.5e4, "white+gm+random_walk"),
    "H2": (model(white=1e-3, gms=((2e-3, 1.0), (1e-3, 100.0))), 3e4, "white+gm+gm"),
    "H3": (model(white=1e-3, q=1.8e-4, b=1.5e-4), 1e4, "quantization+white+bias_instability"),
    "H4": (model(white=5.9e-4, gms=((1e-3, 300.0),)), 2e4, "white+gm"),
    # A flicker floor without quantization (the likelihood family holds it as
    # its GM-sum approximation), 3 h.
    "F": (model(white=1e-3, b=1.5e-4), 3 * HOUR, "white+bias_instability"),
}
SELECTION_ONLY = ("H1", "H2", "H3", "H4", "F")


def parameters(terms):
    """{name: value} of a terms block (GMs sorted by T, as the fit orders them)."""
    out = {}
    if "white" in terms:
        out["white.density"] = terms["white"]["density"]
    gms = sorted(terms.get("gauss_markov", []), key=lambda g: g["tau_c_s"])
    for i, g in enumerate(gms):
        out[f"gauss_markov[{i}].sigma"] = g["sigma"]
        out[f"gauss_markov[{i}].tau_c_s"] = g["tau_c_s"]
    if "random_walk" in terms:
        out["random_walk.density"] = terms["random_walk"]["density"]
    return out


def stderrs(terms):
    out = {}
    if "white" in terms:
        out["white.density"] = terms["white"].get("density_stderr", math.nan)
    gms = sorted(terms.get("gauss_markov", []), key=lambda g: g["tau_c_s"])
    for i, g in enumerate(gms):
        out[f"gauss_markov[{i}].sigma"] = g.get("sigma_stderr", math.nan)
        out[f"gauss_markov[{i}].tau_c_s"] = g.get("tau_c_s_stderr", math.nan)
    if "random_walk" in terms:
        out["random_walk.density"] = terms["random_walk"].get("density_stderr", math.nan)
    return out


def one(job):
    case, seed, auto, fixed, selection = job
    truth, duration, spec = CASES[case]
    y = sn.simulate(truth, duration, RATE, seed=seed)["gyro"][:, 0]
    units = truth["channels"]["gyro/x"]["units"]
    out = {"case": case, "seed": seed}
    if fixed and spec != "white" and case not in SELECTION_ONLY:
        fit = sn.fit(y, RATE, model=spec, name="gyro/x", units=units)
        out.update(usable=fit.usable, spec=fit.spec, values=parameters(fit.terms), se=stderrs(fit.terms))
    if auto:
        taus = [2.0 ** k / RATE for k in range(64) if 2.0 ** k / RATE <= duration / 4]
        true_adev = np.asarray(sn.Model.from_dict(truth).adev(taus))

        def within(f):
            return bool(np.all(np.abs(np.asarray(f.model.adev(taus, rate=RATE)) / true_adev - 1.0) <= 0.10))

        fit = sn.fit(y, RATE, model="auto", selection=selection, name="gyro/x", units=units)
        out["auto"] = fit.spec
        out["auto_adev_within"] = within(fit)
        # What the record allows: the fit of the TRUE structure (at the bound
        # where the bound is reached) against the same 10 % test.
        if spec != "white":
            out["true_adev_within"] = within(sn.fit(y, RATE, model=spec, name="gyro/x", units=units))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--auto-seeds", type=int, default=40)
    ap.add_argument("--cases", default="A,B,C,D,U3,U24,W,H1,H2,H3,H4,F")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--selection-only", action="store_true", help="only the model=auto table")
    ap.add_argument("--selection", default="likelihood", choices=("likelihood", "allan"),
                    help="model=auto's criterion (allan: the Allan criterion alone, for a before/after)")
    args = ap.parse_args()
    cases = args.cases.split(",")
    jobs = []
    for case in cases:
        seeds = args.auto_seeds if case == "W" or case in SELECTION_ONLY or args.selection_only else args.seeds
        jobs += [(case, s, s <= args.auto_seeds, not args.selection_only, args.selection) for s in range(1, seeds + 1)]
    with multiprocessing.Pool(args.jobs) as pool:
        results = pool.map(one, jobs, chunksize=1)

    print(f"sensornoise {sn.__version__}, fs = {RATE:g} Hz, seeds 1..{args.seeds} (auto: 1..{args.auto_seeds}, "
          f"selection={args.selection})\n")
    print("| case | parameter | CRB | RMSE/CRB | log RMSE/CRB | se/sd | cover 95 % | fits (usable) |")
    print("|---|---|---|---|---|---|---|---|")
    for case in cases:
        truth, duration, spec = CASES[case]
        if spec == "white" or case in SELECTION_ONLY or args.selection_only:
            continue
        bound = sn.plan(truth, rate=RATE, duration=duration)["channels"][0]["parameters"]
        crb = {p["name"]: p["relative"] for p in bound}
        true = parameters(truth["channels"]["gyro/x"])
        # Every fit of the true structure counts, usable or not (a term that
        # ended at a bound is part of the estimator's error).
        rows = [r for r in results if r["case"] == case and r.get("spec") == spec]
        for name, t in true.items():
            est = np.array([r["values"][name] for r in rows])
            se = np.array([r["se"][name] for r in rows])
            rel = est / t - 1.0
            lg = np.log(est / t)
            rmse, rmse_log = math.sqrt(np.mean(rel ** 2)), math.sqrt(np.mean(lg ** 2))
            sd = float(np.std(est, ddof=1))
            ok = np.isfinite(se)
            calib = float(np.mean(se[ok]) / sd) if ok.any() and sd > 0 else math.nan
            cover = float(np.mean(np.abs(lg[ok]) <= 1.959964 * se[ok] / est[ok])) if ok.any() else math.nan
            c = crb[name]
            mark = "" if c <= 0.30 else " (not determined)"
            print(f"| {case} | {name} | {100 * c:.3g} %{mark} | {rmse / c:.2f} | {rmse_log / c:.2f} | {calib:.2f} "
                  f"| {100 * cover:.0f} % | {len(rows)} ({sum(bool(r['usable']) for r in rows)}) |")
    print("\n| case | truth | auto picks the truth | ADEV within 10 % | the true structure's fit within 10 % | picks |")
    print("|---|---|---|---|---|---|")
    for case in cases:
        _, _, spec = CASES[case]
        rows = [r for r in results if r["case"] == case and "auto" in r]
        if not rows:
            continue
        picks = {}
        for r in rows:
            picks[r["auto"]] = picks.get(r["auto"], 0) + 1
        hit = sum(r["auto"] == spec for r in rows)
        near = sum(r["auto"] == spec or r["auto_adev_within"] for r in rows)
        if case == "W":
            invented = sum(("random_walk" in r["auto"]) or ("rate_ramp" in r["auto"]) for r in rows)
            hit_text = f"{hit}/{len(rows)}; random walk or ramp invented {invented}/{len(rows)}"
        else:
            hit_text = f"{hit}/{len(rows)}"
        listing = ", ".join(f"{k} {v}" for k, v in sorted(picks.items(), key=lambda kv: -kv[1]))
        oracle = sum(bool(r.get("true_adev_within")) for r in rows)
        oracle_text = f"{oracle}/{len(rows)}" if spec != "white" else "-"
        print(f"| {case} | {spec} | {hit_text} | {near}/{len(rows)} | {oracle_text} | {listing} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
