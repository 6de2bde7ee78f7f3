"""The result of validate(): the Kalman bias estimator's verdict on a model."""

import json

from ._curves import Deviation


class Validation:
    """The model checked by running the Kalman bias estimator it configures
    over the record (docs/theory.md, "The verdict").

    Attributes:
        verdict: "pass", "fail" or "not validated".
        passed: verdict == "pass".
        reasons: why, in words (the failed tests, or what was not possible).
        tests: each statistical test with its statistic, limits and outcome.
        nis_mean: mean normalised innovation squared (1 for a consistent filter).
        steady_state: the filter's bias gain, innovation variance and time constant.
        after: OADEV of the corrected signal y - b_hat (a Deviation), which a
            right model leaves at the predicted white level.
        innovations: OADEV of the normalised innovations.
        corrected: y - b_hat (keep_series=True), else None.
        bias_estimate: b_hat (keep_series=True), else None.
        smoothed_bias: the RTS smoother's bias (smoother=True, keep_series=True).
    """

    def __init__(self, result, y=None):
        j = result["json"]
        self._json = j
        self.channel = result.get("channel")
        self.verdict = j["verdict"]
        self.passed = self.verdict == "pass"
        self.reasons = list(j.get("reasons", []))
        self.notes = list(j.get("notes", []))
        self.tests = j.get("tests", [])
        self.nis_mean = j.get("nis_mean")
        self.steady_state = j.get("steady_state", {})
        self.after = Deviation(result["after"]) if "after" in result else None
        self.innovations = Deviation(result["innovations"]) if "innovations" in result else None
        self.corrected = result.get("corrected")
        self.smoothed_bias = result.get("smoothed_bias")
        self.bias_estimate = y - self.corrected if self.corrected is not None and y is not None else None

    def to_dict(self):
        """The `validation` block of results.json."""
        return json.loads(json.dumps(self._json))

    def __bool__(self):
        return self.passed

    def __repr__(self):
        return f"Validation({self.verdict}: {'; '.join(self.reasons) if self.reasons else 'all tests pass'})"
