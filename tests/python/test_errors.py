"""Errors: the exception classes, and the message the command line prints for
the same failure; nothing on stdout."""
import json
import subprocess
import sys

import numpy as np
import pytest

import sensornoise as sn
from conftest import run_cli


def test_missing_file_is_an_oserror_with_the_cli_message(tmp_path):
    path = tmp_path / "missing.h5"
    with pytest.raises(OSError) as caught:
        sn.read(path)
    assert isinstance(caught.value, sn.RecordingError) and isinstance(caught.value, ValueError)
    code, _, stderr = run_cli("info", path, check=False)
    assert code == 3
    assert stderr.strip() == f"sensornoise info: {caught.value}"


def test_not_hdf5_is_a_recording_error(tmp_path):
    path = tmp_path / "text.h5"
    path.write_text("not hdf5\n")
    with pytest.raises(sn.RecordingError) as caught:
        sn.run(path, tmp_path / "out")
    code, _, stderr = run_cli("run", path, "-o", tmp_path / "out2", check=False)
    assert code == 3 and stderr.strip() == f"sensornoise run: {caught.value}"
    assert not (tmp_path / "out").exists()


def test_nan_samples_name_the_first_index():
    y = np.ones(1000)
    y[17] = np.nan
    y[40] = np.inf
    with pytest.raises(sn.InputError, match="1 NaN and 1 Inf samples, first at index 17"):
        sn.oadev(y, 100)


def test_bad_arguments_are_value_errors():
    y = np.random.default_rng(1).standard_normal(1000)
    with pytest.raises(ValueError, match="statistic|taus|grid"):
        sn.oadev(y, 100, taus="weekly")
    with pytest.raises(sn.UsageError, match="rate"):
        sn.oadev(y, -1)
    with pytest.raises(sn.UsageError, match="window"):
        sn.welch(y, 100, window="triangle")
    with pytest.raises(sn.UsageError, match="--model"):
        sn.fit(y, 100, model="white+pink")
    with pytest.raises(sn.UsageError):
        sn.export(sn.Model.preset("mems"), "ros3")
    with pytest.raises(sn.UsageError, match="3 dimensions"):
        sn.oadev(np.zeros((10, 10, 10)), 100)


def test_too_short_is_an_input_error():
    with pytest.raises(sn.InputError):
        sn.oadev(np.ones(3), 100)
    with pytest.raises(sn.InputError):
        sn.validate(np.ones(50), sn.Model.preset("table1"), 100, channel="gyro/x")


def test_export_warning_and_strict():
    model = sn.Model.from_dict({"sample_rate_hz": 100, "channels": {
        "gyro/x": {"units": "rad/s", "white": {"density": 5.0}, "random_walk": {"density": 1e-5}},
        "accel/x": {"units": "m/s^2", "white": {"density": 0.001}, "random_walk": {"density": 1e-4}}}})
    with pytest.warns(sn.ExportWarning):
        sn.export(model, "px4")
    with pytest.raises(sn.InputError, match="strict"):
        sn.export(model, "px4", strict=True)


def test_nothing_is_printed(capfd, table1_recording, tmp_path):
    y = sn.read(table1_recording)["gyro"][:, 0]
    fit = sn.fit(y, 100, model="white+gm", name="gyro/x", units="rad/s")
    sn.validate(y, fit, 100)
    sn.run(table1_recording, tmp_path / "out")
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def test_unknown_model_text_and_channel():
    with pytest.raises(FileNotFoundError):
        sn.simulate("no-such-preset", 10, 100)
    with pytest.raises(sn.UsageError, match="several channels"):
        sn.validate(np.ones(1000), sn.Model.preset("table1"), 100)


def test_read_results_refuses_a_damaged_file_naming_the_part(table1_recording, tmp_path):
    sn.run(table1_recording, tmp_path / "out")
    results = json.loads((tmp_path / "out" / "results.json").read_text())
    results["channels"][1]["validation"]["nis_mean"] = "high"
    damaged = tmp_path / "damaged.json"
    damaged.write_text(json.dumps(results))
    with pytest.raises(sn.InputError, match=r"channels\[1\]\.validation\.nis_mean: expected a number"):
        sn.read_results(damaged)


@pytest.mark.parametrize("rate", [1e200, 1e12, 1e-9])
def test_a_rate_outside_the_recording_range_is_refused_before_any_work(rate):
    # The range the command line reads recordings under (lib/sample_rate.h);
    # 1e200 once killed the interpreter in the fit.
    y = 0.01 * np.random.default_rng(1).standard_normal(20000)
    for call in (lambda: sn.fit(y, rate), lambda: sn.oadev(y, rate), lambda: sn.simulate("mems", 10, rate=rate)):
        with pytest.raises(sn.InputError, match="required between 1e-06 and 1e[+]09 Hz"):
            call()


@pytest.mark.parametrize("scale", [1e-150, 1e70])
def test_samples_too_small_or_large_for_the_fit_are_an_input_error(scale):
    # 1e-150 once crashed Ceres' covariance SVD and the interpreter with it.
    y = scale * np.random.default_rng(2).standard_normal(20000)
    with pytest.raises(sn.InputError, match="outside 1e-60..1e60"):
        sn.fit(y, 100)


def test_simulate_file_never_replaces_its_own_model(tmp_path):
    # Even with overwrite=True, as `simulate --force` refuses an output that is an input.
    path = tmp_path / "m.yaml"
    path.write_text("sample_rate_hz: 100\nchannels:\n  gyro/x: {units: rad/s, white: {density: 0.01}}\n")
    before = path.read_bytes()
    with pytest.raises(sn.InputError, match="input"):
        sn.simulate_file(sn.Model.load(path), 10, path, overwrite=True)
    with pytest.raises(sn.InputError, match="input"):
        sn.simulate_file(str(path), 10, path, overwrite=True)
    assert path.read_bytes() == before


def test_write_refuses_what_read_would_refuse_and_arguments_are_checked(tmp_path):
    y = np.zeros((100, 17))
    with pytest.raises(sn.InputError, match="at most 16"):
        sn.write(tmp_path / "a.h5", {"gyro": y}, rate=100)
    with pytest.raises(sn.InputError, match="zero samples"):
        sn.write(tmp_path / "b.h5", {"gyro": np.zeros(0)}, rate=100)
    with pytest.raises(sn.InputError, match="at most 4096"):
        sn.write(tmp_path / "c.h5", {"gyro": np.zeros(100)}, rate=100, units={"gyro": "r" * 5000})
    for path in ("a.h5", "b.h5", "c.h5"):
        assert not (tmp_path / path).exists()
    with pytest.raises(sn.UsageError, match="real numbers"):
        sn.write(tmp_path / "d.h5", {"gyro": np.zeros(100, dtype=complex)}, rate=100)
    with pytest.raises(sn.UsageError, match="real numbers"):
        sn.oadev(np.ones(1000) + 1j, 100.0)
    with pytest.raises(sn.UsageError, match="threads"):
        sn.oadev(np.ones(1000), 100.0, threads=-1)


# An argument of the wrong type is a UsageError naming it, one line, before the
# compiled module sees it: never pybind11's "incompatible function arguments"
# or "Unable to cast Python instance" text.
@pytest.mark.parametrize("name, call", [
    ("rate", lambda y, m: sn.oadev(y, "fast")),
    ("confidence", lambda y, m: sn.oadev(y, 100, confidence="x")),
    ("segment", lambda y, m: sn.welch(y, 100, segment="x")),
    ("window", lambda y, m: sn.welch(y, 100, window=3)),
    ("model", lambda y, m: sn.fit(y, 100, model=3)),
    ("max_gm", lambda y, m: sn.fit(y, 100, max_gm="x")),
    ("max_gm", lambda y, m: sn.fit(y, 100, max_gm=2**40)),
    ("seed", lambda y, m: sn.fit(y, 100, seed=-1)),
    ("refine", lambda y, m: sn.fit(y, 100, refine="no")),
    ("signals", lambda y, m: sn.write("never.h5", 5, rate=100)),
    ("format", lambda y, m: sn.export(m, 5)),
    ("rostopic", lambda y, m: sn.export(m, "kalibr", rostopic=7)),
    ("duration", lambda y, m: sn.simulate("table1", "x", 100)),
    ("seed", lambda y, m: sn.simulate("table1", 10, 100, seed=-3)),
    ("channel", lambda y, m: sn.validate(y, m, 100, channel=3)),
    ("jobs", lambda y, m: sn.run("never.h5", "never", jobs=-1)),
])
def test_an_argument_of_the_wrong_type_is_a_usage_error_naming_it(name, call):
    y = np.random.default_rng(5).standard_normal(4096)
    m = sn.Model.from_dict({"sample_rate_hz": 100, "channels": {"gyro/x": {"units": "rad/s",
                                                                            "white": {"density": 0.1}}}})
    with pytest.raises(sn.UsageError) as e:
        call(y, m)
    assert str(e.value).startswith(name + ": "), str(e.value)
    assert "\n" not in str(e.value) and "pybind11" not in str(e.value) and "cast" not in str(e.value)


def test_an_allocation_that_fails_is_a_memory_error_that_says_what_to_do():
    # Run in a child whose address space is capped: taus="all" of 10^6 samples
    # needs two gigabytes of partial sums.
    code = ("import resource, numpy as np, sensornoise as sn\n"
            "x = np.random.default_rng(2).standard_normal(1_000_000)\n"
            "resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))\n"
            "try:\n    sn.oadev(x, 100.0, taus='all')\nexcept MemoryError as e:\n    print(e)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("out of memory: the call needs more memory than this process may use"), done.stdout
