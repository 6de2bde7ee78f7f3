"""Every function of the module against the command line on the same data:
the same libraries behind both, so the numbers agree to 1e-12 (they differ at
most in the rounding of a sum split across threads)."""
import json

import numpy as np
import pytest
import yaml

import sensornoise as sn
from conftest import close, run_cli


def test_simulate_equals_the_cli_stream(table1_recording):
    sim = sn.simulate("table1", 2000, 100, seed=7)
    rec = sn.read(table1_recording, dataset=["/gyro", "/truth/gyro_bias"])
    assert sim["gyro"].shape == (200000, 3)
    np.testing.assert_array_equal(sim["gyro"], rec["gyro"])
    np.testing.assert_array_equal(sim.truth["gyro"], rec["gyro_bias"])


def test_read_gives_the_file_metadata(table1_recording):
    rec = sn.read(table1_recording)
    gyro = rec.signals["gyro"]
    assert (gyro.units, gyro.axes, gyro.rate, gyro.path) == ("rad/s", ["x", "y", "z"], 100.0, "/gyro")
    assert rec.rate == 100.0 and gyro.data.dtype == np.float64 and gyro.data.flags.c_contiguous


@pytest.mark.parametrize("statistic", ["oadev", "adev", "mdev", "ohdev", "totdev"])
def test_allan_family_equals_analyze(table1_recording, table1_analysis, statistic):
    rec = sn.read(table1_recording)
    for axis, channel in enumerate(table1_analysis["channels"]):
        expected = channel["allan_family"][statistic]
        got = getattr(sn, statistic)(rec["gyro"][:, axis], 100, threads=2)
        close(got.taus, expected["tau_s"])
        close(got.dev, expected["adev"])
        close(got.low, expected["adev_low"])
        close(got.high, expected["adev_high"])
        close(got.edf, expected["edf"])
        np.testing.assert_array_equal(got.alpha, expected["alpha"])
        np.testing.assert_array_equal(got.n, expected["term_count"])
        np.testing.assert_array_equal(got.m, expected["m"])


def test_welch_equals_analyze(table1_recording, table1_analysis):
    rec = sn.read(table1_recording)
    for axis, channel in enumerate(table1_analysis["channels"]):
        psd = sn.welch(rec["gyro"][:, axis], 100)
        close(psd.binned_freq, channel["psd"]["freq_hz"])
        close(psd.binned_density, channel["psd"]["density"])
        close(psd.binned_edf, channel["psd"]["edf"])
        np.testing.assert_array_equal(psd.binned_count, channel["psd"]["count"])
        assert (psd.segment, psd.segments) == (channel["psd"]["segment_samples"], channel["psd"]["segments_averaged"])


def test_fft_lines_equal_analyze(tmp_path):
    # A 7.3 Hz tone of 0.02 rad/s peak on white noise: one line.
    rate = 200.0
    sim = sn.simulate(sn.Model.from_dict({"channels": {"gyro/x": {"units": "rad/s", "white": {"density": 0.003}}}}),
                      600, rate, seed=2)
    y = sim["gyro"][:, 0] + 0.02 * np.sin(2 * np.pi * 7.3 * np.arange(sim.samples) / rate)
    path = tmp_path / "tone.h5"
    sn.write(path, {"gyro": y}, rate=rate, units="rad/s")
    out = tmp_path / "a.json"
    run_cli("analyze", path, "--quiet", "-o", out)
    expected = json.loads(out.read_text())["channels"][0]["fft_lines"]
    got = sn.fft_lines(y, rate)
    assert len(got) == len(expected) == 1
    for line, e in zip(got, expected):
        close([line.freq, line.amplitude, line.snr_db], [e["freq_hz"], e["amplitude"], e["snr_db"]])
    assert abs(got[0].freq - 7.3) < 0.01 and abs(got[0].amplitude - 0.02) < 0.002


def _terms(channel_yaml):
    return {k: v for k, v in channel_yaml.items() if k not in ("fit", "classical", "kalman", "units")}


@pytest.mark.parametrize("spec", ["auto", "white+gm"])
def test_fit_equals_the_cli_fit(table1_recording, tmp_path, spec):
    params = tmp_path / "params.yaml"
    run_cli("fit", table1_recording, "--model", spec, "--quiet", "-o", params)
    cli = yaml.safe_load(params.read_text())["channels"]
    rec = sn.read(table1_recording)
    for axis, name in enumerate(["gyro/x", "gyro/y", "gyro/z"]):
        fit = sn.fit(rec["gyro"][:, axis], 100, model=spec, name=name, units="rad/s")
        mine = yaml.safe_load(fit.to_yaml())["channels"][name]
        # params.yaml carries 10 significant digits: the texts of the terms agree exactly.
        assert _terms(mine) == _terms(cli[name])
        assert mine["fit"]["spec"] == cli[name]["fit"]["spec"] == fit.spec
        close(mine["fit"]["objective"], cli[name]["fit"]["objective"], rtol=1e-9)
        assert mine["classical"] == cli[name]["classical"]
        assert fit.usable


@pytest.mark.parametrize("selection", ["likelihood", "allan"])
def test_auto_selection_equals_the_cli(table1_recording, tmp_path, selection):
    params = tmp_path / "params.yaml"
    run_cli("fit", table1_recording, "--model", "auto", "--selection", selection, "--quiet", "-o", params)
    cli = yaml.safe_load(params.read_text())["channels"]
    rec = sn.read(table1_recording)
    for axis, name in enumerate(["gyro/x", "gyro/y", "gyro/z"]):
        fit = sn.fit(rec["gyro"][:, axis], 100, model="auto", selection=selection, name=name, units="rad/s")
        mine = yaml.safe_load(fit.to_yaml())["channels"][name]
        assert mine["fit"]["spec"] == cli[name]["fit"]["spec"] == fit.spec
        assert mine["fit"]["selection_reason"] == cli[name]["fit"]["selection_reason"] == fit.selection_reason
        # The likelihood stage names its data; the Allan criterion alone does not.
        assert ("block means" in fit.selection_reason) == (selection == "likelihood")
    with pytest.raises(sn.UsageError, match="selection"):
        sn.fit(rec["gyro"][:, 0], 100, selection="bayes")


def test_fit_of_a_curve_equals_the_cli_fit_of_analysis_json(table1_recording, tmp_path):
    analysis = tmp_path / "a.json"
    run_cli("analyze", table1_recording, "--quiet", "-o", analysis, "--no-lines")
    params = tmp_path / "params.yaml"
    run_cli("fit", analysis, "--model", "white+gm", "--quiet", "-o", params)
    cli = yaml.safe_load(params.read_text())["channels"]["gyro/x"]
    rec = sn.read(table1_recording)
    # With the whole phase, as `analyze` computes OADEV (its phase in the
    # samples' own memory): the same curve to the last bit (a fit amplifies
    # rounding-level differences of the curve in its poorly determined
    # parameters, e.g. 1e-15 of the curve to 1e-7 of a GM's T here).
    curve = sn.oadev(rec["gyro"][:, 0], 100, low_memory=False)
    psd = sn.welch(rec["gyro"][:, 0], 100)
    mean = float(np.mean(rec["gyro"][:, 0]))
    fit = sn.fit(curve, model="white+gm", name="gyro/x", units="rad/s", psd=psd, mean=mean)
    mine = yaml.safe_load(fit.to_yaml())["channels"]["gyro/x"]
    assert _terms(mine) == _terms(cli)


def test_validate_equals_the_cli_validate(table1_recording, tmp_path):
    params = tmp_path / "params.yaml"
    run_cli("fit", table1_recording, "--model", "white+gm", "--quiet", "-o", params)
    out = tmp_path / "v.json"
    run_cli("validate", table1_recording, "--params", params, "-o", out, "--quiet")
    cli = json.loads(out.read_text())["channels"]
    rec = sn.read(table1_recording, dataset=["/gyro", "/truth/gyro_bias"])
    model = sn.Model.load(params)
    for axis, channel in enumerate(cli):
        # The CLI compares with the simulated truth: the bias variation plus the constant bias.
        v = sn.validate(rec["gyro"][:, axis], model, 100, channel=channel["name"], truth=rec["gyro_bias"][:, axis],
                        truth_bias=_constant_bias(table1_recording, channel["name"]))
        mine = v.to_dict()
        expected = channel["validation"]
        assert mine["verdict"] == expected["verdict"] and mine["reasons"] == expected["reasons"]
        for key in ("nis_mean", "nis_low", "nis_high", "judged_from_tau_s"):
            close(mine[key], expected[key])
        close(mine["allan_after"]["adev"], expected["allan_after"]["adev"])
        close(mine["steady_state"]["bias_gain"], expected["steady_state"]["bias_gain"])
        close(mine["truth"]["bias_rmse"], expected["truth"]["bias_rmse"])


def _constant_bias(path, channel):
    import h5py
    with h5py.File(path, "r") as f:
        model = json.loads(f["truth"].attrs["model"])
    return model["channels"][channel]["bias"]["value"]


@pytest.mark.parametrize("fmt", ["kalibr", "openvins", "px4", "ardupilot", "gazebo", "sdf", "json"])
def test_export_equals_the_cli_export(mems_recording, tmp_path, fmt):
    params = tmp_path / "params.yaml"
    run_cli("fit", mems_recording, "--quiet", "-o", params)
    _, expected, _ = run_cli("export", params, "--format", fmt)
    assert sn.export(sn.Model.load(params), fmt) == expected


@pytest.mark.parametrize("inflate", ["auto", "2.5", "none"])
def test_inflated_export_equals_the_cli_inflated_export(mems_recording, tmp_path, inflate):
    # The fitted file carries the selection's close alternatives: the
    # principled factor covers them, the same in both.
    params = tmp_path / "params.yaml"
    run_cli("fit", mems_recording, "--quiet", "-o", params)
    assert "alternatives:" in params.read_text()
    _, expected, _ = run_cli("export", params, "--format", "kalibr", "--inflate", inflate, "--horizon", "1:300")
    mine = sn.export(sn.Model.load(params), "kalibr", inflate=inflate, horizon="1:300")
    assert mine == expected
    assert ("inflated x" in mine) == (inflate != "none")


def test_run_writes_what_the_cli_run_writes(mems_recording, tmp_path):
    run_cli("run", mems_recording, "-o", tmp_path / "cli", "--quiet")
    result = sn.run(mems_recording, tmp_path / "py")
    cli = json.loads((tmp_path / "cli" / "results.json").read_text())
    mine = result.results
    assert sorted(p.name for p in (tmp_path / "py").iterdir()) == sorted(p.name for p in (tmp_path / "cli").iterdir())
    for a, b in zip(mine["channels"], cli["channels"]):
        for key in ("noise_model", "classical"):
            assert json.dumps(a[key], sort_keys=True) == json.dumps(b[key], sort_keys=True)
        assert a["validation"]["verdict"] == b["validation"]["verdict"]
        close(a["allan"]["adev"], b["allan"]["adev"])
    assert (tmp_path / "py" / "params.yaml").read_text() == (tmp_path / "cli" / "params.yaml").read_text()
    # read_results goes through the library's codec: the same values as the file, as json.load reads it.
    assert sn.read_results(tmp_path / "cli" / "results.json") == cli
    _, stdout, _ = run_cli("run", mems_recording, "-o", tmp_path / "cli", "--force", "--quiet")
    assert [line for line in stdout.splitlines() if not line.startswith("wrote")] == result.channel_lines


def test_run_without_fallback_equals_the_cli_no_fallback(mems_recording, tmp_path):
    # fallback=False is --no-fallback: the same models and verdicts channel by channel.
    run_cli("run", mems_recording, "-o", tmp_path / "cli", "--quiet", "--no-fallback")
    mine = sn.run(mems_recording, tmp_path / "py", fallback=False).results
    cli = json.loads((tmp_path / "cli" / "results.json").read_text())
    for a, b in zip(mine["channels"], cli["channels"]):
        assert a["fit"]["spec"] == b["fit"]["spec"]
        assert a["validation"]["verdict"] == b["validation"]["verdict"]


def test_fit_carries_the_cramer_rao_bounds_of_the_cli(table1_recording, tmp_path):
    params = tmp_path / "params.yaml"
    run_cli("fit", table1_recording, "--model", "white+gm", "--quiet", "-o", params)
    cli = yaml.safe_load(params.read_text())["channels"]["gyro/x"]
    rec = sn.read(table1_recording)
    fit = sn.fit(rec["gyro"][:, 0], 100, model="white+gm", name="gyro/x", units="rad/s")
    close(fit.crb["white.density"], cli["white"]["density_crb"], rtol=1e-9)
    close(fit.crb["gauss_markov[0].tau_c_s"], cli["gauss_markov"][0]["tau_c_s_crb"], rtol=1e-9)
    names = [p["name"] for p in fit.precision["parameters"]]
    assert names == ["white.density", "gauss_markov[0].sigma", "gauss_markov[0].tau_c_s"]
    assert fit.precision["record_length_s"] == 2000.0


@pytest.mark.parametrize("how", ["figures", "params"])
def test_plan_equals_the_cli_plan(table1_recording, tmp_path, how):
    if how == "figures":
        args = ["--arw", "0.3deg/sqrt(h)", "--rrw", "2deg/h/sqrt(h)", "--rate", "200"]
        mine = sn.plan(arw="0.3deg/sqrt(h)", rrw="2deg/h/sqrt(h)", rate=200, duration=3 * 3600,
                       precision={"K": 0.1})
    else:
        params = tmp_path / "params.yaml"
        run_cli("fit", table1_recording, "--model", "white+gm", "--quiet", "-o", params)
        args = [params]
        mine = sn.plan(params, duration=3 * 3600, precision="T=10%")
    extra = ["--precision", "K=10%"] if how == "figures" else ["--precision", "T=10%"]
    _, out, _ = run_cli("plan", *args, "--duration", "3h", *extra, "--json")
    assert json.loads(out) == mine
