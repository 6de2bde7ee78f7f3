"""The result of fit(): the noise model with its uncertainties and diagnostics."""

import json

from ._curves import Deviation, Psd
from ._model import Model


def _by_suffix(terms, suffix, prefix=""):
    """{"white.density": value of "density<suffix>"} over the term blocks."""
    out = {}
    for key, value in terms.items():
        if isinstance(value, dict):
            out.update(_by_suffix(value, suffix, f"{prefix}{key}."))
        elif isinstance(value, list):
            for i, item in enumerate(value):
                if isinstance(item, dict):
                    out.update(_by_suffix(item, suffix, f"{prefix}{key}[{i}]."))
        elif key.endswith(suffix) and value is not None:
            out[prefix + key[: -len(suffix)]] = value
    return out


class Fit:
    """A fitted noise model of one channel (weighted Allan-variance fit with
    Ceres, refined by the exact likelihood for short records; docs/theory.md).

    Attributes:
        model: the fitted Model (one channel), with the record mean as its bias.
        spec: the model's terms, e.g. "white+gm".
        usable: False when the fit did not converge or a parameter ended at a bound.
        terms: the fitted terms and their standard errors, as in params.yaml.
        stderr: the standard errors by name ("white.density", "gauss_markov[0].tau_c_s").
        crb: the Cramér-Rao bound of each parameter for this record, same names
            and units: the smallest 1-sigma any estimator can reach.
        precision: the bounds with their relative size, whether the record
            determines each parameter (<= 30 %), and the record length that
            brings it to 10 % (results.json fit.precision; docs/results.md).
        arw: the effective white density N [units/sqrt(Hz)]: the ARW (gyro) or
            VRW (accel) coefficient at taus well above any fast front-end term.
        candidates: model="auto": every model tried, with its criterion (BIC).
        selection_reason: why the winner won.
        identifiability: per Gauss-Markov term, whether sigma and T are
            separately determined, and the equivalent that is when not.
        classical: the IEEE-952 read-off figures (N, B, K, conventional units).
        quality: the model against the measured curve, tau by tau.
        curve: the Allan curve the fit used (a Deviation); curves: all computed.
        psd: the Welch PSD the fit checked against (a Psd), or None.
        message: the solver's message and the fit's notes, one line.
    """

    def __init__(self, result):
        j = result["json"]
        self._json = j
        self._yaml = result["yaml"]
        self.model = Model.from_yaml(self._yaml, "fit")
        self.spec = result["spec"]
        self.usable = bool(result["usable"])
        self.terms = j["noise_model"]
        self.stderr = _by_suffix(j["noise_model"], "_stderr")
        self.crb = _by_suffix(j["noise_model"], "_crb")
        self.precision = j["fit"].get("precision")
        self.arw = result["effective_white"]
        fit = j["fit"]
        self.candidates = fit.get("candidates", [])
        self.selection_reason = fit.get("selection_reason", "")
        self.identifiability = [
            {key: gm[key] for key in ("identifiable", "note", "random_walk_equivalent", "white_equivalent") if key in gm}
            for gm in j["noise_model"].get("gauss_markov", [])]
        self.classical = j["classical"]
        self.quality = fit.get("quality", {})
        self.message = fit.get("message", "")
        self.curves = [Deviation(c) for c in result["allan"]]
        self.curve = self.curves[0]
        self.psd = Psd(result["psd"]) if result["psd"] is not None else None
        self.analysis = result.get("analysis", {})

    def to_yaml(self):
        """The params.yaml text `sensornoise fit` writes for this channel (terms,
        fit and classical blocks; the Kalman block is derived when it is read)."""
        return self._yaml

    def to_dict(self):
        """{"noise_model", "fit", "classical"}: the channel's blocks of results.json."""
        return json.loads(json.dumps(self._json))

    def __repr__(self):
        return f"Fit({self.spec}, {'usable' if self.usable else 'NOT usable'}, N = {self.arw:.4g}/sqrt(Hz))"
