"""Fixtures of the Python module's tests: the command-line executable the
results are compared with (SENSORNOISE_CLI), and recordings it simulated."""
import json
import os
import subprocess

import numpy as np
import pytest

import sensornoise as sn


def cli_path():
    path = os.environ.get("SENSORNOISE_CLI", "")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("SENSORNOISE_CLI is not set to the sensornoise executable (ctest sets it)")
    return path


def run_cli(*args, check=True):
    """Runs the command line; returns (exit code, stdout, stderr)."""
    done = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True, stdin=subprocess.DEVNULL)
    if check and done.returncode != 0:
        raise AssertionError(f"sensornoise {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}")
    return done.returncode, done.stdout, done.stderr


@pytest.fixture(scope="session")
def table1_recording(tmp_path_factory):
    """A 2000 s Table 1 record at 100 Hz (2e5 samples x 3 axes), simulated by the CLI."""
    path = tmp_path_factory.mktemp("rec") / "table1.h5"
    run_cli("simulate", "--preset", "table1", "--duration", 2000, "--seed", 7, "--quiet", "-o", path)
    return path


@pytest.fixture(scope="session")
def mems_recording(tmp_path_factory):
    """A 6-channel MEMS record, 600 s at 100 Hz."""
    path = tmp_path_factory.mktemp("rec") / "mems.h5"
    run_cli("simulate", "--preset", "mems", "--duration", 600, "--rate", 100, "--seed", 3, "--quiet", "-o", path)
    return path


@pytest.fixture(scope="session")
def table1_analysis(table1_recording, tmp_path_factory):
    """`sensornoise analyze` of the Table 1 record with every statistic, as JSON."""
    out = tmp_path_factory.mktemp("analysis") / "analysis.json"
    run_cli("analyze", table1_recording, "--stats", "oadev,adev,mdev,ohdev,totdev", "--quiet", "-o", out)
    return json.loads(out.read_text())


def close(a, b, rtol=1e-12, atol=0.0):
    """Element-wise |a - b| <= atol + rtol |b|, NaN equal to NaN."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    assert a.shape == b.shape, f"shapes {a.shape} != {b.shape}"
    both_nan = np.isnan(a) & np.isnan(b)
    ok = both_nan | (np.abs(a - b) <= atol + rtol * np.abs(b))
    assert ok.all(), f"differ at {np.flatnonzero(~ok)[:5]}: {a[~ok][:5]} vs {b[~ok][:5]}"
