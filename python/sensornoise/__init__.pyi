# Type stub of the sensornoise package (docs/python.md): what editors complete.
from os import PathLike
from typing import Any, Iterable, Literal, Mapping, NamedTuple, Sequence, overload

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
PathType = str | PathLike[str]
Taus = Literal["octave", "decade", "all"] | int | Sequence[float] | npt.NDArray[np.floating[Any]]

class SensornoiseError(Exception): ...
class UsageError(SensornoiseError, ValueError): ...
class InputError(SensornoiseError, ValueError): ...
class RecordingError(InputError, OSError): ...
class NumericalError(SensornoiseError, RuntimeError): ...
class VerdictFailure(SensornoiseError, RuntimeError): ...
class SpecFailure(SensornoiseError, RuntimeError): ...
class ExportWarning(UserWarning): ...

class Deviation:
    statistic: str
    taus: npt.NDArray[np.float64]
    dev: npt.NDArray[np.float64]
    low: npt.NDArray[np.float64]
    high: npt.NDArray[np.float64]
    edf: npt.NDArray[np.float64]
    alpha: npt.NDArray[np.int32]
    m: npt.NDArray[np.int64]
    n: npt.NDArray[np.int64]
    tau0: float
    samples: int
    confidence: float
    def __init__(self, values: Mapping[str, Any]) -> None: ...
    def __len__(self) -> int: ...
    def to_dict(self) -> dict[str, Any]: ...

class Psd:
    freq: npt.NDArray[np.float64]
    density: npt.NDArray[np.float64]
    binned_freq: npt.NDArray[np.float64]
    binned_density: npt.NDArray[np.float64]
    binned_count: npt.NDArray[np.int64]
    binned_edf: npt.NDArray[np.float64]
    segment: int
    segments: int
    window: str
    rate: float
    def __init__(self, values: Mapping[str, Any]) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...

class Line(NamedTuple):
    freq: float
    amplitude: float
    snr_db: float

class Model:
    effective_white: dict[str, float]
    def __init__(self, yaml_text: str, source: str = ...) -> None: ...
    @classmethod
    def from_yaml(cls, text: str, source: str = ...) -> Model: ...
    @classmethod
    def load(cls, path: PathType) -> Model: ...
    @classmethod
    def preset(cls, name: str) -> Model: ...
    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any], source: str = ...) -> Model: ...
    @property
    def channels(self) -> list[str]: ...
    @property
    def rate(self) -> float | None: ...
    def __getitem__(self, channel: str) -> dict[str, Any]: ...
    @overload
    def adev(self, taus: ArrayLike, channel: str | None = ..., rate: float | None = ...,
             components: Literal[False] = ...) -> npt.NDArray[np.float64]: ...
    @overload
    def adev(self, taus: ArrayLike, channel: str | None = ..., rate: float | None = ...,
             components: Literal[True] = ...) -> dict[str, npt.NDArray[np.float64]]: ...
    @overload
    def psd(self, freq: ArrayLike, channel: str | None = ..., rate: float | None = ...,
            components: Literal[False] = ...) -> npt.NDArray[np.float64]: ...
    @overload
    def psd(self, freq: ArrayLike, channel: str | None = ..., rate: float | None = ...,
            components: Literal[True] = ...) -> dict[str, npt.NDArray[np.float64]]: ...
    def to_yaml(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    def save(self, path: PathType, overwrite: bool = ...) -> None: ...

class Fit:
    model: Model
    spec: str
    usable: bool
    terms: dict[str, Any]
    stderr: dict[str, float]
    crb: dict[str, float]
    precision: dict[str, Any] | None
    arw: float
    candidates: list[dict[str, Any]]
    selection_reason: str
    identifiability: list[dict[str, Any]]
    classical: dict[str, Any]
    quality: dict[str, Any]
    message: str
    curve: Deviation
    curves: list[Deviation]
    psd: Psd | None
    analysis: dict[str, Any]
    def to_yaml(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...

class Validation:
    channel: str | None
    verdict: Literal["pass", "fail", "not validated"]
    passed: bool
    reasons: list[str]
    notes: list[str]
    tests: list[dict[str, Any]]
    nis_mean: float | None
    steady_state: dict[str, float]
    after: Deviation | None
    innovations: Deviation | None
    corrected: npt.NDArray[np.float64] | None
    bias_estimate: npt.NDArray[np.float64] | None
    smoothed_bias: npt.NDArray[np.float64] | None
    def to_dict(self) -> dict[str, Any]: ...
    def __bool__(self) -> bool: ...

class Signal:
    name: str
    path: str
    data: npt.NDArray[np.float64]
    units: str
    axes: list[str]
    rate: float
    rate_source: str
    measured_rate: float | None
    rate_note: str
    time: dict[str, Any]
    element_type: str
    storage: str

class Recording:
    path: str
    signals: dict[str, Signal]
    @property
    def rate(self) -> float: ...
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def __contains__(self, name: object) -> bool: ...
    def keys(self) -> Iterable[str]: ...

class Simulation:
    rate: float
    samples: int
    seed: int
    model: Model
    truth: dict[str, npt.NDArray[np.float64]]
    units: dict[str, str]
    axes: dict[str, list[str]]
    constant_bias: dict[str, list[float]]
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def __contains__(self, name: object) -> bool: ...
    def keys(self) -> Iterable[str]: ...

class RunResult:
    outdir: str
    report: str
    channel_lines: list[str]
    all_pass: bool
    seconds: float
    results: dict[str, Any]
    params: Model

def read(path: PathType, dataset: str | Sequence[str] | None = ..., rate: float | None = ...,
         allow_gaps: bool = ...) -> Recording: ...
def write(path: PathType, signals: Mapping[str, ArrayLike] | Simulation | Recording, rate: float | None = ...,
          units: Mapping[str, str] | str | None = ..., axes: Mapping[str, Sequence[str]] | None = ...,
          overwrite: bool = ...) -> None: ...

def oadev(y: ArrayLike, rate: float, taus: Taus = ..., confidence: float = ..., phase: bool = ..., threads: int = ...,
          edf: Literal["sampled", "greenhall-riley"] = ..., low_memory: bool = ...) -> Deviation | list[Deviation]: ...
def adev(y: ArrayLike, rate: float, taus: Taus = ..., confidence: float = ..., phase: bool = ..., threads: int = ...,
         edf: Literal["sampled", "greenhall-riley"] = ...) -> Deviation | list[Deviation]: ...
def mdev(y: ArrayLike, rate: float, taus: Taus = ..., confidence: float = ..., phase: bool = ..., threads: int = ...,
         edf: Literal["sampled", "greenhall-riley"] = ...) -> Deviation | list[Deviation]: ...
def ohdev(y: ArrayLike, rate: float, taus: Taus = ..., confidence: float = ..., phase: bool = ..., threads: int = ...,
          edf: Literal["sampled", "greenhall-riley"] = ...) -> Deviation | list[Deviation]: ...
def totdev(y: ArrayLike, rate: float, taus: Taus = ..., confidence: float = ..., phase: bool = ...,
           threads: int = ..., edf: Literal["sampled", "greenhall-riley"] = ...) -> Deviation | list[Deviation]: ...
def welch(y: ArrayLike, rate: float, segment: float | None = ..., window: str = ..., overlap: float = ...,
          detrend: Literal["none", "mean", "linear"] = ..., bins_per_decade: int = ...,
          threads: int = ...) -> Psd | list[Psd]: ...
def fft_lines(y: ArrayLike | Psd, rate: float | None = ..., segment: float | None = ..., window: str = ...,
              overlap: float = ..., detrend: str = ..., false_alarm: float = ..., min_freq: float = ...,
              max_freq: float | None = ..., max_lines: int = ..., threads: int = ...) -> list[Line]: ...
def fit(data: ArrayLike | Deviation, rate: float | None = ..., model: str = ..., max_gm: int = ...,
        bootstrap: int = ..., seed: int = ..., refine: bool = ...,
        selection: Literal["likelihood", "allan"] = ..., taus: Taus = ..., confidence: float = ...,
        robust: Literal["auto", "on", "off"] = ..., lines: bool = ..., psd_segment: float | None = ...,
        psd_window: str = ..., psd_overlap: float = ..., detrend: str = ..., skip_start: float = ...,
        exclude: Sequence[str | tuple[float, float]] = ..., name: str = ..., units: str = ...,
        psd: Psd | None = ..., mean: float = ..., threads: int = ...) -> Fit: ...
def validate(y: ArrayLike, model: Model | Fit | PathType | Mapping[str, Any], rate: float, channel: str | None = ...,
             smoother: bool = ..., truth: ArrayLike | None = ..., truth_bias: float = ..., threads: int = ...,
             keep_series: bool = ...) -> Validation: ...
def export(model: Model | Fit | PathType | Mapping[str, Any],
           format: Literal["kalibr", "openvins", "vins", "px4", "px4-qgc", "ardupilot", "gtsam", "gazebo", "sdf", "json"],
           rate: float | None = ..., filter_rate: float | None = ...,
           axis_policy: Literal["worst", "mean", "per_axis"] = ..., rostopic: str = ...,
           rotors_fork: Literal["upstream", "px4"] = ..., link_name: str = ..., robot_namespace: str | None = ...,
           strict: bool = ..., inflate: str | float = ..., horizon: str = ...) -> str: ...
def simulate(model: Model | Fit | PathType | Mapping[str, Any], duration: float, rate: float | None = ...,
             seed: int = ..., truth: bool = ..., threads: int = ...) -> Simulation: ...
def simulate_file(model: Model | Fit | PathType | Mapping[str, Any], duration: float, path: PathType,
                  rate: float | None = ..., seed: int = ..., truth: bool = ..., overwrite: bool = ...,
                  threads: int = ...) -> None: ...
def run(path: PathType, outdir: PathType, model: str = ..., force: bool = ..., jobs: int = ...,
        max_memory_gb: float = ..., smoother: bool = ..., max_gm: int = ..., bootstrap: int = ..., seed: int = ...,
        refine: bool = ..., selection: Literal["likelihood", "allan"] = ..., taus: Taus = ...,
        stats: str | Sequence[str] = ..., confidence: float = ...,
        robust: Literal["auto", "on", "off"] = ..., lines: bool = ..., psd_segment: float | None = ...,
        psd_window: str = ..., psd_overlap: float = ..., detrend: str = ..., skip_start: float = ...,
        exclude: Sequence[str | tuple[float, float]] = ..., dataset: str | Sequence[str] | None = ...,
        rate: float | None = ..., allow_gaps: bool = ..., fallback: bool = ...) -> RunResult: ...
def read_results(path: PathType) -> dict[str, Any]: ...
def plan(model: Model | Fit | PathType | None = None, rate: float | None = None, duration: float | None = None,
         precision: str | dict[str, float] | None = None, arw: str | None = None,
         bias_instability: str | None = None, rrw: str | None = None) -> dict[str, Any]: ...
def presets() -> list[str]: ...
def export_formats() -> list[str]: ...
