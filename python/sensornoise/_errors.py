"""Exceptions of sensornoise. Each carries the one-line message the command
line prints for the same failure (docs/python.md, Errors)."""


class SensornoiseError(Exception):
    """Base of every error sensornoise raises."""


class UsageError(SensornoiseError, ValueError):
    """A bad argument: an unknown name, a value out of range (the CLI's exit 2)."""


class InputError(SensornoiseError, ValueError):
    """Data that cannot be analysed: too short, NaN or Inf, no noise to filter (exit 3)."""


class RecordingError(InputError, OSError):
    """A file that cannot be read or written: missing, not HDF5, corrupt, gaps (exit 3)."""


class NumericalError(SensornoiseError, RuntimeError):
    """A fit that did not converge or ended at a bound (exit 4)."""


class VerdictFailure(SensornoiseError, RuntimeError):
    """A model that fails validation where a pass was required (exit 5)."""


class SpecFailure(SensornoiseError, RuntimeError):
    """A fitted figure outside its datasheet limit where a pass was required (exit 6)."""
