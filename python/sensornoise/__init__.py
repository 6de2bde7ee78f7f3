"""sensornoise: stochastic errors of inertial sensors from static recordings.

The workbench of the `sensornoise` command line, from Python, on numpy arrays
(docs/python.md):

    import sensornoise as sn
    sim = sn.simulate("table1", duration=2e4, rate=100, seed=1)
    y = sim["gyro"][:, 0]
    adev = sn.oadev(y, 100)                 # taus, dev, low, high, edf, alpha
    fit = sn.fit(y, 100, model="white+gm")  # Ceres fit of the noise model
    check = sn.validate(y, fit, 100)        # Kalman bias estimator's verdict
    print(fit.arw, check.verdict, fit.to_yaml())

Units and conventions: samples are rate data (rad/s, m/s^2, ...) unless
phase=True; taus and correlation times in seconds; rates in Hz; white noise N
is the ARW/VRW coefficient (AV = N^2/tau, one-sided PSD level 2 N^2); a
Gauss-Markov sigma is its stationary standard deviation. Samples are used in
place when they are a C-ordered float64 array; any other dtype or layout is
converted (copied) first. Long calls release the GIL; `threads=` splits their
passes. Nothing is printed; errors raise the exceptions of sensornoise._errors
with the command line's message.
"""

import os as _os
import warnings as _warnings

import numpy as _np

from ._errors import (InputError, NumericalError, RecordingError, SensornoiseError, UsageError,  # noqa: F401
                      VerdictFailure, SpecFailure)
from . import _sensornoise as _core
from ._curves import Deviation, Line, Psd
from ._fit import Fit
from ._model import Model, as_model as _as_model
from ._recording import Recording, Signal, Simulation
from ._validation import Validation

__version__ = _core.version

__all__ = ["read", "write", "oadev", "adev", "mdev", "ohdev", "totdev", "welch", "fft_lines", "fit", "validate",
           "export", "simulate", "simulate_file", "run", "read_results", "plan", "presets", "export_formats", "Deviation", "Psd", "Line",
           "Fit", "Model", "Validation", "Recording", "Signal", "Simulation", "RunResult", "ExportWarning",
           "SensornoiseError", "UsageError", "InputError", "RecordingError", "NumericalError", "VerdictFailure",
           "SpecFailure"]


class ExportWarning(UserWarning):
    """A value outside the range the consumer documents (export())."""


def _rate(rate, what="rate"):
    if rate is None:
        raise UsageError(f"{what}: give the sample rate in Hz")
    rate = _number(rate, what)
    if rate <= 0:
        raise UsageError(f"{what} must be a positive sample rate in Hz (got {rate:g})")
    _core._check_rate(rate, what)  # the range a recording's rate must lie in, shared with the command line
    return rate


def _threads(threads, what="threads"):
    """A thread count: 0 (all cores) or a positive integer, as --jobs takes."""
    if isinstance(threads, bool) or not isinstance(threads, (int, _np.integer)) or threads < 0:
        raise UsageError(f"{what}: expected 0 (all cores) or a positive integer, got {_shown(threads)}")
    return int(threads)


# Every argument is checked for its type here, before the compiled module sees
# it, so that a wrong one is a UsageError naming it, not pybind11's cast text.
def _shown(value):
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _number(value, what):
    """A finite float from a Python or numpy number (not a bool, not text)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise UsageError(f"{what}: expected a number, got {_shown(value)}")
    value = float(value)
    if not _np.isfinite(value):
        raise UsageError(f"{what}: expected a finite number, got {value}")
    return value


def _count(value, what):
    """A non-negative integer (seeds, replicate and term counts)."""
    if isinstance(value, bool) or not isinstance(value, (int, _np.integer)) or value < 0 or value >= 2**63:
        raise UsageError(f"{what}: expected an integer >= 0, got {_shown(value)}")
    return int(value)


def _flag(value, what):
    """True or False (numpy's too): bool("no") is True, so text is refused."""
    if not isinstance(value, (bool, _np.bool_)):
        raise UsageError(f"{what}: expected True or False, got {_shown(value)}")
    return bool(value)


def _text(value, what):
    if not isinstance(value, str):
        raise UsageError(f"{what}: expected text, got {_shown(value)}")
    return value


def _check_real(array, name):
    if array.dtype == object or not _np.issubdtype(array.dtype, _np.number):
        raise UsageError(f"{name}: expected numbers, got an array of {array.dtype}")
    if _np.issubdtype(array.dtype, _np.complexfloating):
        raise UsageError(f"{name}: expected real numbers, got an array of {array.dtype} (its imaginary part would be lost)")


def _samples(y, name="y"):
    """A 1-D float64 view of y (no copy when it already is one) or, for a
    2-D (N, k) array, the list of its k columns."""
    array = _np.asarray(y)
    _check_real(array, name)
    if array.ndim == 1:
        return array
    if array.ndim == 2:
        return [_np.ascontiguousarray(array[:, k], dtype=_np.float64) for k in range(array.shape[1])]
    raise UsageError(f"{name}: expected a 1-D array or an (N, k) array of k channels, got {array.ndim} dimensions")


# ---------------------------------------------------------------- recordings

def read(path, dataset=None, rate=None, allow_gaps=False):
    """Reads a recording in sensornoise's HDF5 layout (docs/formats.md).

    Args:
        path: the .h5 file.
        dataset: a dataset name or a list of them ("/gyro", "imu/accel");
            default: /gyro and /accel where present, else every numeric dataset
            with a `units` attribute.
        rate: the sample rate [Hz] when the file has none.
        allow_gaps: read despite gaps in /time (the samples are taken as regular).

    Returns a Recording: rec["gyro"] is an (N, k) float64 array in the
    signal's units; rec.signals["gyro"] has units, axes, rate and the timestamp
    quality. Raises RecordingError naming the file and the problem.
    """
    datasets = [] if dataset is None else [dataset] if isinstance(dataset, str) else [_text(d, "dataset") for d in dataset]
    path = _os.fspath(path)
    return Recording(path, _core._read(path, datasets, None if rate is None else _rate(rate), _flag(allow_gaps, "allow_gaps")))


def _default_axes(k):
    return ["x", "y", "z"] if k == 3 else ["x"] if k == 1 else [str(i) for i in range(k)]


def write(path, signals, rate=None, units=None, axes=None, overwrite=False):
    """Writes a recording in sensornoise's layout (docs/formats.md, Recordings).

    Args:
        path: the .h5 file; written under a temporary name and renamed, so a
            failure never leaves a half-written file. An existing file is an
            error unless `overwrite`.
        signals: {"gyro": (N, 3) array, "accel": ...} (1-D arrays are one
            axis), or a Simulation (its samples, truth and model are written as
            `sensornoise simulate` writes them), or a Recording.
        rate: sample rate [Hz] (taken from a Simulation or Recording).
        units: {"gyro": "rad/s", ...} or one string for every signal.
        axes: {"gyro": ["x", "y", "z"], ...}; default x, y, z for three columns.
    """
    path = _os.fspath(path)
    attributes = []
    entries = []
    if isinstance(signals, Simulation):
        rate = signals.rate
        for name in signals.keys():
            entries.append((f"/{name}", _np.asarray(signals[name], dtype=_np.float64), signals.units[name],
                            signals.axes[name]))
        for name, truth in signals.truth.items():
            entries.append((f"/truth/{name}_bias", truth, signals.units[name], signals.axes[name]))
        attributes += [("/", "generator", f"sensornoise {__version__} python"), ("/", "seed", float(signals.seed))]
        if signals.truth:
            attributes.append(("/truth", "model", signals._model_json))
    else:
        if not isinstance(signals, (Recording, dict)):
            raise UsageError(f"signals: expected a Simulation, a Recording or a mapping of name to array, got "
                             f"{_shown(signals)}")
        if isinstance(signals, Recording):
            rate = signals.rate if rate is None else rate
            units = units or {n: s.units for n, s in signals.signals.items()}
            axes = axes or {n: s.axes for n, s in signals.signals.items()}
            signals = {n: s.data for n, s in signals.signals.items()}
        if not signals:
            raise UsageError("write: no signals")
        for name, data in signals.items():
            _check_real(_np.asarray(data), name)
            array = _np.asarray(data, dtype=_np.float64)
            k = 1 if array.ndim == 1 else array.shape[1] if array.ndim == 2 else -1
            if k < 1:
                raise UsageError(f"{name}: expected a 1-D or (N, k) array")
            unit = units.get(name, "") if isinstance(units, dict) else (units or "")
            axis_names = list(axes[name]) if isinstance(axes, dict) and name in axes else _default_axes(k)
            entries.append((name if name.startswith("/") else f"/{name}", array, unit, axis_names))
    _core._write(path, entries, _rate(rate), _flag(overwrite, "overwrite"), attributes)


# ---------------------------------------------------------------- analysers

def _allan(statistic, y, rate, taus, confidence, phase, threads, edf, low_memory=False):
    rate = _rate(rate)
    grid, factors = "octave", None
    if isinstance(taus, str):
        grid = taus
    elif isinstance(taus, int) and not isinstance(taus, bool):
        grid = str(taus)
    else:
        tau = _np.asarray(taus, dtype=_np.float64).ravel()
        if tau.size == 0 or not _np.all(_np.isfinite(tau)) or _np.any(tau <= 0):
            raise UsageError("taus: expected 'octave', 'decade', 'all', K (per decade) or positive taus in seconds")
        factors = sorted({max(1, int(round(t * rate))) for t in tau})
    edf = _text(edf, "edf")
    data = _samples(y)
    if isinstance(data, list):
        return [Deviation(_core._allan(c, rate, statistic, grid, factors, _number(confidence, "confidence"), _flag(phase, "phase"),
                                       _threads(threads), edf, _flag(low_memory, "low_memory"))) for c in data]
    return Deviation(_core._allan(data, rate, statistic, grid, factors, _number(confidence, "confidence"), _flag(phase, "phase"), _threads(threads),
                                  edf, _flag(low_memory, "low_memory")))


_ALLAN_DOC = """{title} of y (NIST SP 1065 eq. {equation}).

    Args:
        y: samples, 1-D, or (N, k) for k channels (one result per column).
            Rate data [units] unless phase=True (then phase [units*s], e.g. a
            clock's time error in s).
        rate: sample rate [Hz]; tau0 = 1/rate.
        taus: "octave" (m = 1, 2, 4, ...), "decade" (1, 2, 4, 10, 20, ...),
            "all", an int K (K log-spaced taus per decade), or taus in seconds
            (rounded to whole samples). Taus beyond the statistic's limit
            (n/{stop} samples) are dropped.
        confidence: two-sided level of [low, high] (0.683 = 1 sigma).
        phase: the samples are phase, not rate.
        threads: threads of the pass over the samples; 0: all cores (results do not depend on it).
        edf: "sampled" (exact EDF of the sampled white and random-walk rate
            noise, Greenhall-Riley otherwise) or "greenhall-riley" (as Stable32).

    Returns a Deviation (taus, dev, low, high, edf, alpha, m, n), or a list of
    them for a 2-D y. Same units as y (rate input).
    """


def oadev(y, rate, taus="octave", confidence=0.683, phase=False, threads=0, edf="sampled", low_memory=True):
    return _allan("oadev", y, rate, taus, confidence, phase, threads, edf, low_memory)


def adev(y, rate, taus="octave", confidence=0.683, phase=False, threads=0, edf="sampled"):
    return _allan("adev", y, rate, taus, confidence, phase, threads, edf)


def mdev(y, rate, taus="octave", confidence=0.683, phase=False, threads=0, edf="sampled"):
    return _allan("mdev", y, rate, taus, confidence, phase, threads, edf)


def ohdev(y, rate, taus="octave", confidence=0.683, phase=False, threads=0, edf="sampled"):
    return _allan("ohdev", y, rate, taus, confidence, phase, threads, edf)


def totdev(y, rate, taus="octave", confidence=0.683, phase=False, threads=0, edf="sampled"):
    return _allan("totdev", y, rate, taus, confidence, phase, threads, edf)


oadev.__doc__ = _ALLAN_DOC.format(title="Overlapping Allan deviation", equation="(11)", stop=4) + """
    low_memory: (rate input) compute without a phase buffer: memory ~3 % of
        y's instead of 100 %, the same curve to rounding (1e-12), about 1.5x
        the time; False holds the phase (n + 1 doubles) for the fastest walk.
    """
adev.__doc__ = _ALLAN_DOC.format(title="Non-overlapping Allan deviation", equation="(7)", stop=5)
mdev.__doc__ = _ALLAN_DOC.format(title="Modified Allan deviation", equation="(14)", stop=4)
ohdev.__doc__ = _ALLAN_DOC.format(title="Overlapping Hadamard deviation (insensitive to a linear rate drift)",
                                  equation="(19)", stop=4)
totdev.__doc__ = _ALLAN_DOC.format(title="Total deviation", equation="(25)", stop=2)


def welch(y, rate, segment=None, window="hann", overlap=0.5, detrend="mean", bins_per_decade=20, threads=0):
    """One-sided Welch power spectral density of y [units^2/Hz] (Welch 1967).

    White noise of coefficient N has the level 2 N^2 (docs/theory.md).

    Args:
        y: rate samples, 1-D (or (N, k): one Psd per column).
        rate: sample rate [Hz].
        segment: segment length [s]; default the largest power of two <= 2^16
            samples that leaves at least 16 half-overlapping segments.
        window: "hann", "hamming", "blackman-harris", "flat-top".
        overlap: fraction shared by consecutive segments, in [0, 1).
        detrend: per-segment "none", "mean" or "linear".
        bins_per_decade: log-frequency bins of the binned spectrum (0: none).
        threads: threads over the segments (0: all cores).

    Returns a Psd (freq, density, binned_freq, binned_density, binned_edf, ...).
    """
    rate = _rate(rate)
    segment_s = 0.0 if segment is None else _number(segment, "segment")
    data = _samples(y)
    window, detrend = _text(window, "window"), _text(detrend, "detrend")
    one = lambda c: Psd(_core._welch(c, rate, segment_s, 0, window, _number(overlap, "overlap"), detrend,  # noqa: E731
                                     _count(bins_per_decade, "bins_per_decade"),
                                     _threads(threads)))
    return [one(c) for c in data] if isinstance(data, list) else one(data)


def fft_lines(y, rate=None, segment=None, window="hann", overlap=0.5, detrend="mean", false_alarm=1e-3,
              min_freq=0.0, max_freq=None, max_lines=64, threads=0):
    """Spectral lines (tones: vibration, mains hum, dither) above the local
    noise floor of the Welch spectrum, the search `sensornoise analyze` makes.

    Args:
        y: rate samples (1-D), or a Psd from welch() (then rate, segment,
            window and detrend are those of that Psd; give its overlap).
        rate, segment, window, overlap, detrend, threads: as for welch().
        false_alarm: probability that pure Gaussian noise yields any line.
        min_freq, max_freq: the band searched [Hz] (max_freq None: Nyquist).
        max_lines: the strongest lines kept.

    Returns a list of Line(freq [Hz], amplitude [units, peak], snr_db), by frequency.
    """
    psd = y if isinstance(y, Psd) else welch(y, rate, segment, window, overlap, detrend, 20, threads)
    if isinstance(psd, list):
        raise UsageError("fft_lines: give one channel (a 1-D array)")
    found = _core._lines_in_psd(psd.to_dict(), _number(overlap, "overlap"), _number(false_alarm, "false_alarm"), _number(min_freq, "min_freq"),
                                0.0 if max_freq is None else _number(max_freq, "max_freq"), _count(max_lines, "max_lines"))
    return [Line(d["freq"], d["amplitude"], d["snr_db"]) for d in found]


# ---------------------------------------------------------------- fit, validate, export

def _analysis_settings(taus, stats, confidence, robust, lines, psd_segment, psd_window, psd_overlap, detrend,
                       phase, skip_start, exclude):
    if not isinstance(stats, str):
        stats = ",".join(_text(s, "stats") for s in stats)
    return {"taus": str(taus), "stats": stats,
            "confidence": _number(confidence, "confidence"), "robust": _text(robust, "robust"), "lines": _flag(lines, "lines"),
            "psd_segment_s": 0.0 if psd_segment is None else _number(psd_segment, "psd_segment"), "psd_window": _text(psd_window, "psd_window"),
            "psd_overlap": _number(psd_overlap, "psd_overlap"), "detrend": _text(detrend, "detrend"), "phase": _flag(phase, "phase"),
            "skip_start_s": _number(skip_start, "skip_start"),
            "exclude": [e if isinstance(e, str) else f"{float(e[0])!r}:{float(e[1])!r}" for e in exclude]}


def fit(data, rate=None, model="auto", max_gm=3, bootstrap=0, seed=1, refine=True, selection="likelihood", taus="octave",
        confidence=0.683, robust="auto", lines=True, psd_segment=None, psd_window="hann", psd_overlap=0.5,
        detrend="mean", skip_start=0.0, exclude=(), name="signal/x", units="", psd=None, mean=0.0, threads=0):
    """Fits the noise model of one channel, as `sensornoise fit` does.

    From samples: the channel is screened (resolution, outliers, warm-up),
    analysed (OADEV with EDF, Welch PSD, lines), and the model fitted by
    weighted least squares of the Allan variance (Ceres), checked against the
    PSD, and for a short record refined by the exact likelihood.
    From a Deviation (a curve alone, optionally with a Psd): the Allan fit only.

    Args:
        data: rate samples (1-D array) or a Deviation from oadev().
        rate: sample rate [Hz] (not needed for a Deviation).
        model: "auto" (terms chosen by BIC among quantization, white,
            bias_instability, gm (up to max_gm), random_walk, rate_ramp) or
            terms joined by '+', e.g. "white+gm", "white+gm+gm+random_walk".
        bootstrap, seed: parametric bootstrap replicates of the fit, and their seed.
        refine: the likelihood refinement of white+GM[+RW] and white+RW fits.
        selection: model="auto" from samples: "likelihood" chooses the terms by
            the exact likelihood of the samples after the Allan search, "allan"
            keeps the Allan criterion's choice.
        taus, confidence, robust ("auto" | "on" | "off"), lines, psd_segment [s],
        psd_window, psd_overlap, detrend, skip_start [s], exclude ([(t0, t1)] in
            s): the analysis, as the command line's flags.
        name, units: the channel's name ("gyro/x": <signal>/<axis>) and units
            ("rad/s") in the result's params.yaml; export() needs known units.
        psd, mean: with a Deviation, the Psd to check against and the record mean.
        threads: threads of the analysis passes and the bootstrap (0: all cores).

    Returns a Fit: model, spec, usable, terms, stderr, arw, candidates,
    identifiability, classical, quality, curve, psd; to_yaml() gives params.yaml.
    Raises NumericalError only for errors; an unusable fit is returned with
    usable False and the reason in message.
    """
    fit_settings = {"model": _text(model, "model"), "max_gm": _count(max_gm, "max_gm"),
                    "bootstrap": _count(bootstrap, "bootstrap"), "seed": _count(seed, "seed"),
                    "refine": _flag(refine, "refine"), "selection": _text(selection, "selection"),
                    "threads": _threads(threads)}
    name, units = _text(name, "name"), _text(units, "units")
    if isinstance(data, Deviation):
        return Fit(_core._fit_curve(data.to_dict(), None if psd is None else psd.to_dict(), name, units,
                                    _number(mean, "mean"), fit_settings))
    samples = _samples(data)
    if isinstance(samples, list):
        raise UsageError("fit: give one channel (a 1-D array); fit each column on its own")
    settings = _analysis_settings(taus, "oadev", confidence, robust, lines, psd_segment, psd_window, psd_overlap,
                                  detrend, False, skip_start, exclude)
    return Fit(_core._fit_samples(samples, _rate(rate), name, units, settings, fit_settings, _threads(threads)))


def validate(y, model, rate, channel=None, smoother=False, truth=None, truth_bias=0.0, threads=0, keep_series=False):
    """Validates a noise model by the Kalman bias estimator it configures, as
    `sensornoise validate` does: the filter runs over y, and the verdict
    judges the innovations (NIS, whiteness) and the Allan deviation of the
    corrected signal against what the model predicts.

    Args:
        y: rate samples of the channel (1-D).
        model: a Fit, a Model, a params.yaml path or text, or a preset name.
        rate: sample rate [Hz].
        channel: which channel of a multi-channel model ("gyro/x").
        smoother: also run the RTS smoother.
        truth, truth_bias: a simulation's bias variation and constant bias, to
            compare the estimate with (NEES).
        threads: threads of the whiteness products and Allan passes (0: all cores).
        keep_series: return the corrected signal and the bias estimate.

    Returns a Validation: verdict, passed, reasons, tests, after, innovations, ...
    """
    m = _as_model(model)
    samples = _samples(y)
    if isinstance(samples, list):
        raise UsageError("validate: give one channel (a 1-D array)")
    truth_array = None if truth is None else _np.ascontiguousarray(truth, dtype=_np.float64)
    result = _core._validate(samples, _rate(rate), m._text, m._source, "" if channel is None else _text(channel, "channel"), _flag(smoother, "smoother"),
                             truth_array, _number(truth_bias, "truth_bias"), _threads(threads), _flag(keep_series, "keep_series"))
    return Validation(result, _np.asarray(samples, dtype=_np.float64) if keep_series else None)


def export(model, format, rate=None, filter_rate=None, axis_policy="worst", rostopic="/imu0", rotors_fork="upstream",
           link_name="", robot_namespace=None, strict=False, inflate="none", horizon="1:600"):
    """A model as a consumer's noise parameters, the text `sensornoise export` writes.

    Args:
        model: a Model (or Fit, params.yaml path or text) with the channels to export.
        format: "kalibr", "openvins", "vins", "px4", "px4-qgc", "ardupilot", "gtsam", "gazebo", "sdf" or "json".
        rate: the IMU rate [Hz] (default: the model's recording rate).
        filter_rate: the EKF prediction rate [Hz] for px4/ardupilot/json
            (default: the autopilot's own).
        axis_policy: "worst" or "mean" over the axes of a sensor ("per_axis": json only).
        rostopic: kalibr/openvins topic; rotors_fork: "upstream" or "px4" (gazebo);
        link_name, robot_namespace: gazebo plugin fields (robot_namespace None:
            a placeholder to fill in; "" an empty namespace, which RotorS takes).
        strict: raise InputError on a value outside the consumer's range
            instead of an ExportWarning.
        inflate: "auto" (each channel's principled factor on the noise density
            and random walk: the smallest whose predicted drift bounds the
            fitted model at its 95 % upper bound and its close alternatives),
            a number, or "none" (the sensor's own values); the file states
            the principled factor either way (docs/robotics.md, Inflation).
        horizon: "FROM:TO" seconds the principled factor covers.

    Returns the file's text.
    """
    m = _as_model(model)
    format, axis_policy, rostopic = _text(format, "format"), _text(axis_policy, "axis_policy"), _text(rostopic, "rostopic")
    rotors_fork, link_name = _text(rotors_fork, "rotors_fork"), _text(link_name, "link_name")
    if robot_namespace is not None:
        robot_namespace = _text(robot_namespace, "robot_namespace")
    text, problems = _core._export(m._text, m._source, format, None if rate is None else _rate(rate),
                                   None if filter_rate is None else _number(filter_rate, "filter_rate"), axis_policy, rostopic,
                                   rotors_fork, link_name, robot_namespace, str(inflate), str(horizon))
    if strict and problems:
        raise InputError(f"{m._source}: {problems[0]} (strict)")
    for problem in problems:
        _warnings.warn(problem, ExportWarning, stacklevel=2)
    return text


# ---------------------------------------------------------------- simulation and the whole job

def simulate(model, duration, rate=None, seed=1, truth=True, threads=0):
    """Simulates a noise model (seeded, reproducible bit for bit; the stream
    `sensornoise simulate` writes for the same model, rate and seed).

    Args:
        model: a preset name ("table1", "mems"), a Model, a Fit or a params.yaml path.
        duration: record length [s].
        rate: sample rate [Hz] (default: the model's, else 100).
        seed: the random seed; each channel has its own stream.
        truth: also return the simulated bias variation.
        threads: threads over the channels (0: all cores; results do not depend on it).

    Returns a Simulation: sim["gyro"] is the (N, 3) array, sim.truth["gyro"]
    the bias variation, sim.model the model with its rate.
    """
    m = _as_model(model)
    return Simulation(_core._simulate(m._text, m._source, _number(duration, "duration"), None if rate is None else _rate(rate),
                                      _count(seed, "seed"), _flag(truth, "truth"), _threads(threads)))


def simulate_file(model, duration, path, rate=None, seed=1, truth=True, overwrite=False, threads=0):
    """Simulates a model straight into a recording, in bounded memory, exactly
    as `sensornoise simulate` writes it."""
    m = _as_model(model)
    _core._simulate_to_file(m._text, m._source, _number(duration, "duration"), None if rate is None else _rate(rate), _count(seed, "seed"),
                            _os.fspath(path), _flag(overwrite, "overwrite"), _flag(truth, "truth"), _threads(threads))


def plan(model=None, rate=None, duration=None, precision=None, arw=None, bias_instability=None, rrw=None):
    """How long to record, or how precise a record will be: the Cramér-Rao
    bound of each parameter for one contiguous record (`sensornoise plan`,
    docs/commands.md; docs/theory.md, "Precision and record length").

    Args:
        model: a fitted Model, Fit or params.yaml path; or None with datasheet
            figures arw= (or a VRW / noise density), bias_instability=, rrw=,
            each a string with its spec-file unit ("0.3deg/sqrt(h)", "5deg/h").
        rate: the sample rate [Hz] (default: the model's; required with figures).
        duration: a record length [s]: the precision each parameter reaches.
        precision: targets, "K=10%,T=30%" (or a dict {"K": 0.1}): the record
            length each needs. Without targets every parameter aims at 10 %.

    Returns the plan as `plan --json` writes it: per channel, per parameter,
    its value, and "relative" / "determined" at the duration and "length_s"
    for the target.
    """
    if isinstance(precision, dict):
        precision = ",".join(f"{k}={float(v)}" for k, v in precision.items())
    text, source = "", ""
    if model is not None:
        m = _as_model(model)
        text, source = m._text, m._source
    return _core._plan(text, source, arw, bias_instability, rrw, None if rate is None else _rate(rate),
                       None if duration is None else _number(duration, "duration"), precision or "")


def read_results(path):
    """results.json as a dict, read through the library's one codec.

    The file must be one that `run` or `analyze` wrote (docs/results.md): a
    damaged or hand-edited file raises InputError naming the JSON path of the
    part at fault ("channels[1].validation.nis_mean: expected a number").
    """
    return _core._read_results(_os.fspath(path))


class RunResult:
    """What run() leaves: the files in `outdir` and their summary.

    Attributes:
        outdir: the output folder; report: the path of report.html.
        channel_lines: the one-line summary per channel `sensornoise run` prints
            (effective white level N, bias instability, GM terms, model, verdict).
        all_pass: every validated channel passes.
        results: results.json as a dict; params: params.yaml as a Model.
        seconds: wall time.
    """

    def __init__(self, outdir, summary):
        self.outdir = outdir
        self.report = _os.path.join(outdir, "report.html")
        self.channel_lines = list(summary["channel_lines"])
        self.all_pass = bool(summary["all_pass"])
        self.seconds = summary["seconds"]
        self.results = read_results(_os.path.join(outdir, "results.json"))
        self.params = Model.load(_os.path.join(outdir, "params.yaml"))

    def __repr__(self):
        return f"RunResult({self.outdir}: " + "; ".join(self.channel_lines) + ")"


def run(path, outdir, model="auto", force=False, jobs=0, max_memory_gb=2.0, smoother=False, max_gm=3, bootstrap=0,
        seed=1, refine=True, selection="likelihood", taus="octave", stats="oadev", confidence=0.683, robust="auto", lines=True,
        psd_segment=None, psd_window="hann", psd_overlap=0.5, detrend="mean", skip_start=0.0, exclude=(),
        dataset=None, rate=None, allow_gaps=False, fallback=True):
    """The whole job of `sensornoise run` on a recording: every channel
    analysed, fitted and validated; results.json, params.yaml, the exports and
    report.html / report.md written into `outdir` (docs/results.md).

    The folder is created, or must hold only an earlier run's files (replaced
    with force=True). Arguments are the command line's flags (fallback=False:
    --no-fallback, keep an auto-selected model that fails its own check). Raises
    NumericalError after writing the files when a channel's fit is not usable
    (as `run` exits 4).

    Returns a RunResult (channel_lines, all_pass, results, params, report).
    """
    analysis = _analysis_settings(taus, stats, confidence, robust, lines, psd_segment, psd_window, psd_overlap,
                                  detrend, False, skip_start, exclude)
    fit_settings = {"model": _text(model, "model"), "max_gm": _count(max_gm, "max_gm"),
                    "bootstrap": _count(bootstrap, "bootstrap"), "seed": _count(seed, "seed"),
                    "refine": _flag(refine, "refine"), "selection": _text(selection, "selection")}
    datasets = [] if dataset is None else [dataset] if isinstance(dataset, str) else list(dataset)
    outdir = _os.fspath(outdir)
    summary = _core._run(_os.fspath(path), outdir, _flag(force, "force"), analysis, fit_settings, datasets,
                         None if rate is None else _rate(rate), _flag(allow_gaps, "allow_gaps"), _threads(jobs, "jobs"), _number(max_memory_gb, "max_memory_gb"),
                         _flag(smoother, "smoother"), _flag(fallback, "fallback"))
    return RunResult(outdir, summary)


def presets():
    """The names of the built-in sensor models."""
    return _core._preset_names().split(", ")


def export_formats():
    """The formats export() writes."""
    return list(_core._export_formats())
