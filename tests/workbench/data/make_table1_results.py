#!/usr/bin/env python3
"""Writes table1_results.json: a realistic results.json of the seed paper's
Table 1 sensor (docs/results.md) computed from the
closed forms of docs/theory.md, so that the report can be developed and tested
without the pipeline.

Truth: white N = 0.01 rad/s/sqrt(Hz) (per-sample variance 0.01 at 100 Hz),
first-order GM with sigma^2 = 0.01 / 0.015 / 0.02 (rad/s)^2, T = 1e4 s;
L = 2e5 s at 100 Hz .

* "measured" ADEV = exact theory (white + sampled GM, docs/theory.md) times a
  log-normal scatter of relative std 1/sqrt(2 edf) (the chi-square spread of
  an ADEV estimate), fixed seed; 68.3 % bounds from the chi-square
  quantiles (Wilson-Hilferty approximation) with that EDF.
* EDF: the simple white-FM and RW-FM formulas of NIST SP 1065, mixed by the
  share of the AV each term contributes (illustrative, not the exact EDF).
* PSD: the exact one-sided AR(1)+white spectrum in log bins, scattered by the
  bin's relative std.
* Kalman: the steady-state gain (docs/theory.md, "The Kalman bias estimator"); after correction the ADEV is
  N sqrt(1-K)/sqrt(tau) with white-FM scatter.
* The fitted model deliberately differs from the truth by about one standard
  error (sigma, T), as a real fit would.

Run: python3 make_table1_results.py > table1_results.json
"""
import hashlib
import json
import math
import random

FS = 100.0
TAU0 = 1.0 / FS
DURATION = 2.0e5
N_SAMPLES = int(DURATION * FS)
WHITE_N = 0.01
T_TRUE = 1.0e4
AXES = [("x", 0.01), ("y", 0.015), ("z", 0.02)]
# Fitted values a fit could plausibly return (about one standard error off).
FITTED = {"x": (0.0962, 9120.0), "y": (0.1281, 11040.0), "z": (0.1392, 9650.0)}

rng = random.Random(952)


def gm_av_sampled(sigma2, t_c, m):
    """The sampled GM AVAR (docs/theory.md, "The fit"), expm1 form."""
    a = TAU0 / t_c
    num = (-m * math.expm1(-2 * a) - 3 * math.expm1(-a) + 4 * math.expm1(-(m + 1) * a)
           - math.expm1(-(2 * m + 1) * a))
    return sigma2 * num / (m * m * math.expm1(-a) ** 2)


def edf_white(m, n):
    big_n = n + 1
    return (3 * (big_n - 1) / (2 * m) - 2 * (big_n - 2) / big_n) * 4 * m * m / (4 * m * m + 5)


def edf_rw(m, n):
    big_n = n + 1
    return ((big_n - 2) / m * ((big_n - 1) ** 2 - 3 * m * (big_n - 1) + 4 * m * m)
            / (big_n - 3) ** 2)


def chi2_quantile(p_z, nu):
    """Wilson-Hilferty: chi2_p(nu) ~ nu (1 - 2/(9nu) + z sqrt(2/(9nu)))^3."""
    return nu * (1 - 2 / (9 * nu) + p_z * math.sqrt(2 / (9 * nu))) ** 3


def bounds(adev, edf):
    # 68.3 % two-sided: z = -1 / +1 quantiles of the chi-square.
    low = adev * math.sqrt(edf / chi2_quantile(+1.0, edf))
    high = adev * math.sqrt(edf / chi2_quantile(-1.0, edf))
    return low, high


def octave_ms():
    ms, m = [], 1
    while m * TAU0 <= DURATION / 4:
        ms.append(m)
        m *= 2
    return ms


def curve(statistic="oadev"):
    """A curve as results.json carries it (every statistic has these fields)."""
    return {"statistic": statistic, "sample_period_s": TAU0, "samples": N_SAMPLES, "confidence": 0.683,
            "tau_s": [], "adev": [], "adev_low": [], "adev_high": [], "edf": [], "m": [], "term_count": [],
            "alpha": []}


def allan(sigma2):
    out = curve()
    for m in octave_ms():
        av_w = WHITE_N ** 2 / (m * TAU0)
        av_g = gm_av_sampled(sigma2, T_TRUE, m)
        share = av_w / (av_w + av_g)
        edf = 1.0 / (share / edf_white(m, N_SAMPLES) + (1 - share) / edf_rw(m, N_SAMPLES))
        adev = math.sqrt(av_w + av_g) * math.exp(rng.gauss(0, 1) / math.sqrt(2 * edf))
        low, high = bounds(adev, edf)
        for k, v in (("tau_s", m * TAU0), ("adev", adev), ("adev_low", low), ("adev_high", high), ("edf", edf)):
            out[k].append(float(f"{v:.6g}"))
        out["m"].append(m)
        out["term_count"].append(N_SAMPLES - 2 * m + 1)
        out["alpha"].append(0)  # white FM dominates at short tau; illustrative
    return out


def psd(sigma2):
    segment = 2 ** 17
    df = FS / segment
    segments = 2 * N_SAMPLES // segment - 1  # 50 % overlap
    out = {"window": "hann", "segment_samples": segment, "segments_averaged": segments, "sample_rate_hz": FS,
           "freq_hz": [], "density": [], "count": [], "edf": []}
    phi = math.exp(-TAU0 / T_TRUE)
    k = 1
    while k <= segment // 2:
        k_hi = max(k + 1, int(math.ceil(k * 10 ** (1 / 20))))
        k_hi = min(k_hi, segment // 2 + 1)
        count = k_hi - k
        f = df * (k + k_hi - 1) / 2
        s = math.sin(math.pi * f * TAU0)
        gm = 2 * TAU0 * sigma2 * (1 - phi * phi) / ((1 - phi) ** 2 + 4 * phi * s * s)
        density = 2 * WHITE_N ** 2 + gm
        # Welch with 50 % Hann overlap: about 0.95 * segments independent averages per ordinate.
        rel = 1 / math.sqrt(0.95 * segments * count)
        out["freq_hz"].append(float(f"{f:.6g}"))
        out["density"].append(float(f"{density * math.exp(rng.gauss(0, rel)):.6g}"))
        out["count"].append(count)
        out["edf"].append(float(f"{2 * 0.95 * segments * count:.6g}"))
        k = k_hi
    return out


def kalman_gain(sigma2):
    phi2 = math.exp(-2 * TAU0 / T_TRUE)
    r = WHITE_N ** 2 / TAU0
    qd = sigma2 * (1 - phi2)
    beta = qd - (1 - phi2) * r
    p_minus = (beta + math.sqrt(beta * beta + 4 * qd * r)) / 2
    return p_minus / (p_minus + r)


def validation(sigma2, nis_mean):
    k = kalman_gain(sigma2)
    after = curve()
    white = {"tau_s": [], "adev": []}
    band = {"name": "corrected signal", "tau_s": [], "adev": [], "expected": [], "accept_low": [],
            "accept_high": [], "tested": [], "apart": [], "above": 0, "below": 0}
    for m in octave_ms():
        tau = m * TAU0
        pred = WHITE_N * math.sqrt(1 - k) / math.sqrt(tau)
        edf = edf_white(m, N_SAMPLES)
        adev = pred * math.exp(rng.gauss(0, 1) / math.sqrt(2 * edf))
        low, high = bounds(adev, edf)
        for key, v in (("tau_s", tau), ("adev", adev), ("adev_low", low), ("adev_high", high), ("edf", edf)):
            after[key].append(float(f"{v:.6g}"))
        after["m"].append(m)
        after["term_count"].append(N_SAMPLES - 2 * m + 1)
        after["alpha"].append(0)
        # The verdict's band: 99.9 % (z = 3.29) of the chi-square spread of ADEV.
        for key, v in (("tau_s", tau), ("adev", adev), ("expected", pred),
                       ("accept_low", pred * math.exp(-3.29 / math.sqrt(2 * edf))),
                       ("accept_high", pred * math.exp(3.29 / math.sqrt(2 * edf)))):
            band[key].append(float(f"{v:.6g}"))
        band["tested"].append(True)
        band["apart"].append(False)
        white["tau_s"].append(float(f"{tau:.6g}"))
        white["adev"].append(float(f"{pred:.6g}"))
    half95 = 1.96 * math.sqrt(2 / N_SAMPLES)  # 95 % chi-square interval of the NIS mean
    half = 3.29 * math.sqrt(2 / N_SAMPLES)  # 99.9 % two-sided: the verdict's test level
    floor = 0.002  # a practical floor on the NIS tolerance
    bound = 1.96 / math.sqrt(N_SAMPLES)
    lags = 1000
    rho = [rng.gauss(0, 1 / math.sqrt(N_SAMPLES)) for _ in range(lags)]
    q_lb = N_SAMPLES * sum(r * r for r in rho)
    r_var = WHITE_N ** 2 / TAU0
    p_minus = k * r_var / (1 - k)
    return {
        "verdict": "pass",
        "reasons": [
            "ADEV of the normalised innovations inside its 99.9 % EDF band at all 23 taus",
            f"NIS mean {nis_mean:.4f} inside [{1 - max(half, floor):.4f}, {1 + max(half, floor):.4f}]",
            "innovation autocorrelation: 0 of 1000 lags outside the family-wise bound",
        ],
        "notes": ["the bias filter also removes true low-frequency rotation: valid on a stationary recording only"],
        "nis_mean": nis_mean,
        "nis_low": float(f"{1 - half95:.6g}"),
        "nis_high": float(f"{1 + half95:.6g}"),
        "nis_confidence": 0.95,
        "nis_accept": [float(f"{1 - max(half, floor):.6g}"), float(f"{1 + max(half, floor):.6g}")],
        "judged_from_tau_s": 0.0,
        "tests": 2 * len(octave_ms()) + lags + 1,
        "levels": {"family_wise_level": 0.001, "nis_floor": floor, "adev_floor": 0.1, "autocorrelation_floor": 0.01,
                   "rule": "a true model fails a record with probability at most family_wise_level (Bonferroni "
                           "over every tau, lag and statistic); a deviation smaller than its floor never fails"},
        "test_level": float(f"{0.001 / (2 * len(octave_ms()) + lags + 1):.6g}"),
        "steady_state": {"bias_gain": float(f"{k:.6g}"), "innovation_variance": float(f"{p_minus + r_var:.6g}"),
                         "time_constant_s": float(f"{TAU0 / k:.4g}")},
        "allan_after": after,
        "predicted_white": white,
        "corrected_band": band,
        # The normalised innovations against sqrt(tau0/tau): the same shape, unit variance.
        "innovation_band": dict(band, name="normalised innovations"),
        "final_bias": {"value": float(f"{rng.gauss(0, 0.01):.6g}"), "std": float(f"{math.sqrt(k * r_var):.6g}")},
        "whiteness": {
            "lags": list(range(1, lags + 1)),
            "autocorrelation": [float(f"{r:.3g}") for r in rho],
            "bound": float(f"{bound:.3g}"),
            "limit": float(f"{bound * 1.7:.3g}"),
            "expected_lag1": 0.0,
            "outside": sum(1 for r in rho if abs(r) > bound),
            "ljung_box": float(f"{q_lb:.1f}"),
            "ljung_box_lags": lags,
            "ljung_box_p_value": float(f"{rng.uniform(0.2, 0.8):.3f}"),
        },
    }


def screening():
    """A clean float64 record: not quantized, Gaussian outliers only, no warm-up drift."""
    return {"resolution": {"distinct_values": 65537, "distinct_capped": True, "quantized": False, "lsb": 0.0},
            "outliers": {"count": 0, "fraction": 0.0, "largest_sigma": 5.2, "threshold_sigma": 6.0,
                         "robust_sigma": 0.1, "expected_gaussian": 0.04, "first_positions": [],
                         "far_above_gaussian": False, "replaced": 0},
            "shocks": [],
            "warmup": {"window_s": 1800.0, "change": 1.0e-4, "change_sigma": 2.0e-4, "significant": False}}


def channel(axis, sigma2, nis_mean):
    a = allan(sigma2)
    sigma_fit, t_fit = FITTED[axis]
    i_min = min(range(len(a["adev"])), key=lambda i: a["adev"][i])
    # Read-offs (IEEE 952 Annex C): N at tau = 1 s on the theory line, B from the minimum,
    # K on the +1/2 asymptote (the GM's random-walk equivalent sigma sqrt(2/T)).
    k_true = math.sqrt(2 * sigma2 / T_TRUE)
    white_fit = float(f"{WHITE_N * (1 + rng.gauss(0, 3e-4)):.6g}")
    bias = float(f"{rng.gauss(0, math.sqrt(sigma2 * 2 * T_TRUE / DURATION)):.4g}")
    return {
        "name": f"gyro/{axis}",
        "units": "rad/s",
        "sample_rate_hz": FS,
        "samples": N_SAMPLES,
        "mean": bias,
        "allan": a,
        "allan_family": {"oadev": a},
        "psd": psd(sigma2),
        "fft_lines": [],
        "warnings": [],
        "notes": [],
        "screening": screening(),
        "timings_s": {"analysis": 1.4, "fit": 0.2, "validation": 1.1},
        "noise_model": {
            "white": {"density": white_fit, "density_stderr": 1.1e-5},
            "gauss_markov": [{
                "sigma": sigma_fit, "tau_c_s": t_fit,
                "sigma_stderr": float(f"{0.75 * math.sqrt(T_TRUE / DURATION) * sigma_fit:.3g}"),
                "tau_c_s_stderr": float(f"{1.75 * math.sqrt(T_TRUE / DURATION) * t_fit:.3g}"),
                "identifiable": True,
            }],
            "bias": {"value": bias},
        },
        "classical": {
            "method": "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from "
                      "the +1/2 line at tau = 3 s",
            "N": float(f"{math.sqrt(WHITE_N ** 2 + gm_av_sampled(sigma2, T_TRUE, 100)):.5g}"), "N_tau_s": 1.0,
            "B": float(f"{a['adev'][i_min] / 0.664:.5g}"), "B_tau_s": a["tau_s"][i_min],
            "K": float(f"{k_true * (1 + rng.gauss(0, 0.03)):.5g}"), "K_tau_s": 3.0,
        },
        "validation": validation(sigma2, nis_mean),
    }


def main():
    channels = [channel(axis, s2, nis) for (axis, s2), nis in zip(AXES, (1.0003, 1.0000, 1.0005))]
    kalibr = (
        "# Kalibr IMU noise parameters (sensornoise; white = N, random walk = K_eq of the GM)\n"
        "rostopic: /imu0\n"
        "update_rate: 100.0\n"
        "gyroscope_noise_density: 0.0100      # [rad/s/sqrt(Hz)]\n"
        "gyroscope_random_walk: 0.00141       # [rad/s^2/sqrt(Hz)]\n"
    )
    px4 = (
        "# PX4 EKF2 parameters (sensornoise)\n"
        "param set EKF2_GYR_NOISE 0.0100\n"
        "param set EKF2_GYR_B_NOISE 0.00141\n"
    )
    doc = {
        "tool": {"name": "sensornoise", "version": "0.1.0"},
        "recording": {
            "path": "table1_demo.h5",
            "size_bytes": 480_212_992,
            "sha256": hashlib.sha256(b"sensornoise table1 example").hexdigest(),
            "sample_rate_hz": FS,
            "samples": N_SAMPLES,
            "duration_s": DURATION,
            # Each signal as results.json describes it.
            "signals": [{"path": "/gyro", "shape": [N_SAMPLES, 3], "type": "float64", "units": "rad/s",
                         "axes": ["x", "y", "z"], "samples": N_SAMPLES, "sample_rate_hz": FS,
                         "rate_source": "root attribute sample_rate_hz", "storage": "contiguous"}],
        },
        "channels": channels,
        "provenance": {
            "command_line": "sensornoise run --demo -o demo_out",
            "options": {
                "analysis": {"confidence": 0.683, "detrend": "mean", "exclude": [], "lines": True,
                             "phase_input": False, "psd_overlap": 0.5, "psd_segment_s": 1310.72,
                             "psd_window": "hann", "robust": "auto", "skip_start_s": 0.0, "stats": "oadev",
                             "taus": "octave"},
                "fit": {"bootstrap": 0, "max_gm": 3, "model": "auto", "refine": True, "seed": 1},
                "model": "auto", "max_gm": 3, "bootstrap": 0, "jobs": 2, "max_memory_gb": 2.0,
                "channels_at_once": 2, "streamed": None, "threads_per_channel": 1, "smoother": False},
            "timings_s": {"channels": {c["name"]: c["timings_s"] for c in channels}, "demo_simulation": 2.9,
                          "total_before_report": 10.4},
        },
        "exports": {"kalibr": kalibr, "px4": px4},
    }
    print(json.dumps(doc, indent=1))


if __name__ == "__main__":
    main()
