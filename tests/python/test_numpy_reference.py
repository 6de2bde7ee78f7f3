"""sensornoise.oadev against an independent overlapping Allan deviation in
numpy (allantools' algorithm: phase by cumulative sum, NIST SP 1065 eq. 11),
and the confidence intervals against the chi-square quantiles of scipy."""
import numpy as np
import pytest
from scipy import stats

import sensornoise as sn


def numpy_oadev(y, rate, m):
    tau0 = 1.0 / rate
    x = np.concatenate(([0.0], np.cumsum(y - y.mean()))) * tau0
    out = []
    for mj in m:
        d = x[2 * mj:] - 2.0 * x[mj:-mj] + x[:-2 * mj]
        out.append(np.sqrt(np.sum(d * d) / (2.0 * d.size)) / (mj * tau0))
    return np.array(out)


@pytest.mark.parametrize("n", [1000, 100003])
def test_oadev_equals_numpy(n):
    rng = np.random.default_rng(n)
    y = 0.3 * rng.standard_normal(n) + np.cumsum(1e-3 * rng.standard_normal(n)) + 5.0
    dev = sn.oadev(y, 50.0)
    np.testing.assert_array_equal(dev.m, [2 ** k for k in range(20) if 2 ** k <= n // 4])
    # numpy's phase is a double cumulative sum: rounding error ~ sqrt(n) eps |x|
    # per point against our long-double one, far below 1e-10 of a deviation here.
    np.testing.assert_allclose(dev.dev, numpy_oadev(y, 50.0, dev.m), rtol=1e-10)
    np.testing.assert_allclose(dev.taus, dev.m / 50.0, rtol=1e-15)


def test_interval_is_the_chi_square_interval_of_its_edf():
    y = np.random.default_rng(5).standard_normal(20000)
    dev = sn.oadev(y, 1.0, confidence=0.9)
    lo = dev.dev * np.sqrt(dev.edf / stats.chi2.ppf(0.95, dev.edf))
    hi = dev.dev * np.sqrt(dev.edf / stats.chi2.ppf(0.05, dev.edf))
    np.testing.assert_allclose(dev.low, lo, rtol=1e-9)
    np.testing.assert_allclose(dev.high, hi, rtol=1e-9)


def test_white_noise_deviation_follows_the_closed_form():
    # White rate noise of density N: ADEV = N / sqrt(tau) (docs/theory.md);
    # at m = 1 the edf is ~ n, so the estimate is within 4 sigma = 4 / sqrt(2 edf).
    rate, density = 100.0, 0.02
    y = density * np.sqrt(rate) * np.random.default_rng(9).standard_normal(10 ** 6)
    dev = sn.oadev(y, rate, taus=[0.01, 0.1, 1.0])
    expected = density / np.sqrt(dev.taus)
    assert np.all(np.abs(dev.dev / expected - 1) < 4 / np.sqrt(2 * dev.edf))


def test_explicit_taus_round_to_whole_samples():
    y = np.random.default_rng(2).standard_normal(4000)
    dev = sn.oadev(y, 10.0, taus=[0.1, 0.26, 1.0, 1.0])
    np.testing.assert_array_equal(dev.m, [1, 3, 10])
