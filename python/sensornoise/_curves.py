"""Results of the analysers: Allan-family curves, Welch spectra, spectral lines."""

from typing import NamedTuple



class Deviation:
    """An Allan-family deviation curve (NIST SP 1065 estimators).

    Attributes (arrays have one entry per tau):
        statistic: "oadev", "adev", "mdev", "ohdev" or "totdev".
        taus: averaging times tau = m * tau0 [s].
        dev: the deviation, in the signal's units (rate input) or per second
            of the phase's units (phase input).
        low, high: the two-sided confidence interval at `confidence` (chi-square
            with `edf` degrees of freedom).
        edf: equivalent degrees of freedom of the variance at each tau.
        alpha: the identified power-law noise exponent at each tau.
        m: averaging factors; n: number of terms averaged (Stable32's '#').
        tau0: sample period [s]; samples: rate samples the curve came from.
    """

    __slots__ = ("statistic", "taus", "dev", "low", "high", "edf", "alpha", "m", "n", "tau0", "samples",
                 "confidence")

    def __init__(self, values):
        for key in self.__slots__:
            setattr(self, key, values[key])

    def __len__(self):
        return len(self.taus)

    def __repr__(self):
        return (f"Deviation({self.statistic}, {len(self)} taus from {self.taus[0]:.3g} s to "
                f"{self.taus[-1]:.3g} s, {self.samples} samples)" if len(self) else f"Deviation({self.statistic}, empty)")

    def to_dict(self):
        """The curve as a dict of arrays and numbers (what fit() accepts back)."""
        return {key: getattr(self, key) for key in self.__slots__}


class Psd:
    """A one-sided Welch power spectral density [units^2/Hz].

    White noise of coefficient N (AV = N^2/tau) has the level 2 N^2.

    Attributes:
        freq, density: full-resolution ordinates k fs/N, k = 1 .. N/2 [Hz], [units^2/Hz].
        binned_freq, binned_density: the log-frequency binned spectrum.
        binned_count: ordinates in each bin; binned_edf: each bin's degrees of
            freedom (its relative standard deviation is sqrt(2/edf)).
        segment: Welch segment length [samples]; segments: segments averaged.
        window: the window's name; rate: sample rate [Hz].
    """

    __slots__ = ("freq", "density", "binned_freq", "binned_density", "binned_count", "binned_edf", "segment",
                 "segments", "window", "rate")

    def __init__(self, values):
        for key in self.__slots__:
            setattr(self, key, values[key])

    def __repr__(self):
        return (f"Psd({len(self.freq)} ordinates to {self.freq[-1] if len(self.freq) else 0:.4g} Hz, "
                f"{self.segments} segments of {self.segment}, {self.window})")

    def to_dict(self):
        return {key: getattr(self, key) for key in self.__slots__}


class Line(NamedTuple):
    """A spectral line (tone) above the local noise floor."""

    freq: float
    """frequency [Hz]"""
    amplitude: float
    """sinusoid amplitude, peak [units]"""
    snr_db: float
    """line power over the floor in one equivalent noise bandwidth [dB]"""


