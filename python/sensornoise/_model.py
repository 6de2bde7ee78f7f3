"""Noise models: the params.yaml document (docs/formats.md, params.yaml) a fit
writes, validate and export read, and simulate draws from."""

import json
import os

import numpy as np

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
        self._init(described, yaml_text, yaml_text, source)

    def _init(self, described, text, yaml_text, source):
        # `_text` is what the libraries parse: the user's own params.yaml, or the
        # model as JSON with every digit (params.yaml keeps 10 significant digits,
        # which would move a simulated stream off the command line's).
        self._text = text
        self._yaml = yaml_text
        self._source = source
        self._dict = described["model"]
        self.effective_white = dict(described["effective_white"])

    @classmethod
    def _from_described(cls, described, source, text=None):
        model = cls.__new__(cls)
        model._init(described, text if text is not None else described["json"], described["yaml"], source)
        return model

    @classmethod
    def from_yaml(cls, text, source="<yaml>"):
        """A model from params.yaml text."""
        return cls(text, source)

    @classmethod
    def load(cls, path):
        """A model from a params.yaml file (as written by `sensornoise fit`)."""
        path = os.fspath(path)
        described = _core._read_model(path)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        model = cls.__new__(cls)
        model._init(described, text, text, path)
        return model

    @classmethod
    def preset(cls, name):
        """A built-in sensor model: "table1" (the seed paper's Table 1 gyro), "mems"."""
        return cls._from_described(_core._preset(name), "preset " + name)

    @classmethod
    def from_dict(cls, mapping, source="<dict>"):
        """A model from a mapping in the params.yaml schema, e.g.
        {"sample_rate_hz": 100, "channels": {"gyro/x": {"units": "rad/s",
        "white": {"density": 0.01}, "gauss_markov": [{"sigma": 0.1, "tau_c_s": 1e4}]}}}."""
        text = json.dumps(mapping)
        return cls._from_described(_core._parse_model(text, source), source, text)

    @property
    def channels(self):
        return list(self._dict["channels"].keys())

    @property
    def rate(self):
        return self._dict.get("sample_rate_hz")

    def __getitem__(self, channel):
        """The terms of one channel as a dict (values and standard errors)."""
        return self._dict["channels"][channel]

    def _channel_and_tau0(self, channel, rate):
        rate = self.rate if rate is None else rate
        if rate is None:
            raise ValueError("the model has no sample rate: give rate=")
        return channel or "", 1.0 / float(rate)

    def adev(self, taus, channel=None, rate=None, components=False):
        """The model's Allan deviation at `taus` [s] (rounded to whole samples
        of 1/rate), in closed form (docs/theory.md): the sampled forms of GM
        and random walk, the bias-instability plateau. With components=True, a
        dict of each term's deviation and the "total"."""
        channel, tau0 = self._channel_and_tau0(channel, rate)
        m = [max(1, int(round(float(t) / tau0))) for t in np.atleast_1d(taus)]
        curves = _core._model_adev(self._text, self._source, channel, m, tau0)
        return dict(curves) if components else curves["total"]

    def psd(self, freq, channel=None, rate=None, components=False):
        """The model's one-sided PSD [units^2/Hz] at `freq` [Hz] (sampled forms;
        white noise N has the level 2 N^2). components=True: per term and "total"."""
        channel, tau0 = self._channel_and_tau0(channel, rate)
        curves = _core._model_psd(self._text, self._source, channel, [float(f) for f in np.atleast_1d(freq)], tau0)
        return dict(curves) if components else curves["total"]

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
