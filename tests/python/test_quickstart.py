"""The README's first Python line works as written, in a fresh interpreter."""
import subprocess
import sys

import numpy as np

import sensornoise as sn


def test_the_readme_line():
    line = ("import sensornoise as sn; print(sn.oadev(sn.simulate('table1', 1e4, 100, seed=1)['gyro'][:, 0], "
            "100).dev[:3])")
    done = subprocess.run([sys.executable, "-c", line], capture_output=True, text=True, check=True)
    printed = np.array(done.stdout.strip().strip("[]").split(), dtype=float)
    # Table 1: white N = 0.01 rad/s/sqrt(Hz) dominates the first taus, ADEV = N / sqrt(tau)
    # within the chi-square spread of ~1e6 samples (edf ~ 1e6 at m = 1: 0.1 % per sigma).
    expected = 0.01 / np.sqrt(np.array([0.01, 0.02, 0.04]))
    assert printed.shape == (3,) and np.all(np.abs(printed / expected - 1) < 0.02)
    assert done.stderr == ""


def test_version_and_names():
    assert sn.__version__.count(".") == 2
    assert "table1" in sn.presets() and "kalibr" in sn.export_formats()
