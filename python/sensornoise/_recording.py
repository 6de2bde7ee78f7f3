"""Recordings as arrays: what read() and simulate() return."""

from . import _sensornoise as _core
from ._model import Model


class Signal:
    """One signal of a recording: an (N, k) float64 array and its metadata.

    Attributes:
        name: "gyro"; path: the dataset, "/gyro".
        data: (N, k) samples in `units` (integer storage scaled to them).
        units: e.g. "rad/s"; axes: the k axis names, e.g. ["x", "y", "z"].
        rate: sample rate [Hz], the nominal one from time stamps
            (docs/formats.md); rate_source: where it came from;
            measured_rate: 1 / the time stamps' mean step (None without
            them); rate_note: a rate error the stamps show ("" when none).
        time: timestamp quality of the /time dataset (present, nominal period,
            jitter, gaps, duplicates, out-of-order steps).
    """

    __slots__ = ("name", "path", "data", "units", "axes", "rate", "rate_source", "measured_rate", "rate_note", "time",
                 "element_type", "storage")

    def __init__(self, values):
        for key in self.__slots__:
            setattr(self, key, values[key])

    def __repr__(self):
        return f"Signal({self.path}, {self.data.shape[0]} x [{', '.join(self.axes)}], {self.units}, {self.rate:g} Hz)"


class Recording:
    """A recording read by read(): its signals by name; rec["gyro"] is the
    (N, k) array, rec.signals["gyro"] the Signal with its metadata."""

    def __init__(self, path, signals):
        self.path = path
        self.signals = {s["name"]: Signal(s) for s in signals}

    @property
    def rate(self):
        """The sample rate of the first signal [Hz]."""
        return next(iter(self.signals.values())).rate

    def __getitem__(self, name):
        return self.signals[name].data

    def __contains__(self, name):
        return name in self.signals

    def keys(self):
        return self.signals.keys()

    def __repr__(self):
        return f"Recording({self.path}: {', '.join(repr(s) for s in self.signals.values())})"


class Simulation:
    """A simulated record: sim["gyro"] is the (N, k) array of samples, and
    sim.truth["gyro"] the simulated bias variation (GM, random-walk and flicker
    states, without the constant bias), what a Kalman filter should estimate.

    Attributes:
        rate: sample rate [Hz]; samples: N; seed: the stream's seed.
        model: the Model simulated (with the rate).
        units, axes: per signal.
        constant_bias: per signal, the constant bias of each axis [units].
    """

    def __init__(self, result):
        self.rate = result["rate"]
        self.samples = result["samples"]
        self.seed = result["seed"]
        self.model = Model._from_described(_core._parse_model(result["model_json"], "simulation"), "simulation")
        self._model_json = result["model_json"]
        self._signals = {s["name"]: s for s in result["signals"]}
        self.truth = {name: s["truth"] for name, s in self._signals.items() if s["truth"] is not None}
        self.units = {name: s["units"] for name, s in self._signals.items()}
        self.axes = {name: list(s["axes"]) for name, s in self._signals.items()}
        self.constant_bias = {name: list(s["constant_bias"]) for name, s in self._signals.items()}

    def __getitem__(self, name):
        return self._signals[name]["data"]

    def __contains__(self, name):
        return name in self._signals

    def keys(self):
        return self._signals.keys()

    def __repr__(self):
        return (f"Simulation({', '.join(f'{n} {self[n].shape}' for n in self.keys())}, {self.rate:g} Hz, "
                f"seed {self.seed})")
