"""Noise models: the params.yaml document (docs/formats.md, params.yaml) a fit
writes, validate and export read, and simulate draws from."""

import json
import os

from . import _sensornoise as _core


class Model:
    """A noise model of one or more channels ("gyro/x", ...), in each channel's
    own units and seconds.

    Build one with Model.load(path), Model.from_yaml(text), Model.preset(name),
    Model.from_dict(mapping), or take fit(...).model. Its text is the
    params.yaml the command line reads, so a model gives the same numbers in
    Python and in `sensornoise validate` / `export`.

    Attributes:
        channels: the channel names, in file order.
        rate: the recording's sample rate [Hz], or None.
        effective_white: per channel, the white-noise density N [units/sqrt(Hz)]
            seen at taus well above a fast front-end term (the ARW or VRW
            coefficient; AV = N^2/tau).
    """

    def __init__(self, yaml_text, source="<model>"):
        described = _core._parse_model(yaml_text, source)
        self._init(described, yaml_text, source)

    def _init(self, described, yaml_text, source):
        self._yaml = yaml_text
        self._source = source
        self._dict = described["model"]
        self.effective_white = dict(described["effective_white"])

    @classmethod
    def _from_described(cls, described, source, yaml_text=None):
        model = cls.__new__(cls)
        model._init(described, yaml_text if yaml_text is not None else described["yaml"], source)
        return model

    @classmethod
    def from_yaml(cls, text, source="<yaml>"):
        """A model from params.yaml text."""
        return cls(text, source)

    @classmethod
    def load(cls, path):
        """A model from a params.yaml file (as written by `sensornoise fit`)."""
        path = os.fspath(path)
        return cls._from_described(_core._read_model(path), path)

    @classmethod
    def preset(cls, name):
        """A built-in sensor model: "table1" (the seed paper's Table 1 gyro), "mems"."""
        return cls._from_described(_core._preset(name), "preset " + name)

    @classmethod
    def from_dict(cls, mapping, source="<dict>"):
        """A model from a mapping in the params.yaml schema, e.g.
        {"sample_rate_hz": 100, "channels": {"gyro/x": {"units": "rad/s",
        "white": {"density": 0.01}, "gauss_markov": [{"sigma": 0.1, "tau_c_s": 1e4}]}}}."""
        described = _core._parse_model(json.dumps(mapping), source)
        return cls._from_described(described, source)

    @property
    def channels(self):
        return list(self._dict["channels"].keys())

    @property
    def rate(self):
        return self._dict.get("sample_rate_hz")

    def __getitem__(self, channel):
        """The terms of one channel as a dict (values and standard errors)."""
        return self._dict["channels"][channel]

    def to_yaml(self):
        """The params.yaml text."""
        return self._yaml

    def to_dict(self):
        """The model as a JSON-like dict (the noise_model schema of results.json)."""
        return json.loads(json.dumps(self._dict))

    def save(self, path, overwrite=False):
        """Writes the params.yaml text to `path` (refuses an existing file unless `overwrite`)."""
        with open(os.fspath(path), "w" if overwrite else "x", encoding="utf-8") as f:
            f.write(self._yaml)

    def __repr__(self):
        return f"Model({', '.join(self.channels)}; rate {self.rate} Hz)"


def as_model(model):
    """A Model from what a user may pass: a Model, a Fit, a params.yaml path,
    a preset name, params.yaml text or a mapping."""
    if isinstance(model, Model):
        return model
    if hasattr(model, "model") and isinstance(model.model, Model):
        return model.model
    if isinstance(model, dict):
        return Model.from_dict(model)
    if isinstance(model, (str, os.PathLike)):
        text = os.fspath(model)
        if "\n" not in text and os.path.exists(text):
            return Model.load(text)
        if text in _core._preset_names().split(", "):
            return Model.preset(text)
        if "\n" in text or ":" in text:
            return Model.from_yaml(text)
        raise FileNotFoundError(f"{text}: no such params.yaml file, and not a preset "
                                f"({_core._preset_names()})")
    raise TypeError(f"expected a Model, a Fit, a params.yaml path or text, a preset name or a mapping, "
                    f"not {type(model).__name__}")
