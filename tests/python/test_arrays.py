"""Arrays in: C-ordered float64 used in place, anything else converted to it
first; 2-D arrays are k channels; the caller's array is never modified."""
import tracemalloc

import numpy as np
import pytest

import sensornoise as sn

RATE = 100.0


@pytest.fixture(scope="module")
def y():
    return np.random.default_rng(11).standard_normal(50000)


def same(a, b):
    np.testing.assert_array_equal(a.dev, b.dev)
    np.testing.assert_array_equal(a.edf, b.edf)


def test_float32_equals_its_float64_values(y):
    y32 = y.astype(np.float32)
    same(sn.oadev(y32, RATE), sn.oadev(y32.astype(np.float64), RATE))
    np.testing.assert_array_equal(sn.welch(y32, RATE).density, sn.welch(y32.astype(np.float64), RATE).density)


def test_integer_counts_are_converted(y):
    counts = np.round(y * 1000).astype(np.int16)
    same(sn.oadev(counts, RATE), sn.oadev(counts.astype(np.float64), RATE))


def test_strided_slices_and_fortran_columns(y):
    same(sn.oadev(y[::2], RATE), sn.oadev(np.ascontiguousarray(y[::2]), RATE))
    same(sn.oadev(y[::-1], RATE), sn.oadev(y[::-1].copy(), RATE))
    f = np.asfortranarray(np.stack([y, 2 * y], axis=1))
    same(sn.oadev(f[:, 1], RATE), sn.oadev(2 * y, RATE))


def test_two_dimensional_arrays_are_channels(y):
    block = np.stack([y, 3 * y, y[::-1]], axis=1)
    curves = sn.oadev(block, RATE)
    assert len(curves) == 3
    for k in range(3):
        same(curves[k], sn.oadev(np.ascontiguousarray(block[:, k]), RATE))
    assert len(sn.welch(block, RATE)) == 3


def test_lists_are_accepted(y):
    same(sn.oadev(list(y[:1000]), RATE), sn.oadev(y[:1000], RATE))


def test_the_input_is_not_modified(y):
    before = y.copy()
    sn.oadev(y, RATE)
    sn.fit(y, RATE, model="white")
    sn.validate(y, sn.Model.from_dict({"channels": {"g/x": {"units": "rad/s", "white": {"density": 0.1}}}}), RATE)
    np.testing.assert_array_equal(y, before)


def test_float64_input_is_not_copied(y):
    # A conversion allocates an n-sample numpy array, which tracemalloc sees;
    # the C++ phase buffer is mapped outside Python's allocator.
    big = np.random.default_rng(1).standard_normal(10 ** 6)
    tracemalloc.start()
    sn.oadev(big, RATE)
    _, peak_native = tracemalloc.get_traced_memory()
    tracemalloc.reset_peak()
    sn.oadev(big.astype(np.float32), RATE)
    _, peak_converted = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak_native < 0.05 * big.nbytes
    assert peak_converted > 0.9 * big.nbytes


def test_recording_round_trip(tmp_path, y):
    block = np.stack([y, -y], axis=1)
    sn.write(tmp_path / "r.h5", {"accel": block, "temp": y[:, None] * 0 + 20.0}, rate=RATE,
             units={"accel": "m/s^2", "temp": "degC"}, axes={"accel": ["x", "y"], "temp": ["t"]})
    rec = sn.read(tmp_path / "r.h5", dataset=["/accel", "/temp"])
    np.testing.assert_array_equal(rec["accel"], block)
    assert rec.signals["accel"].axes == ["x", "y"] and rec.signals["temp"].units == "degC"
    with pytest.raises(OSError):
        sn.write(tmp_path / "r.h5", {"accel": block}, rate=RATE, units="m/s^2")
    sn.write(tmp_path / "r.h5", rec, overwrite=True)
    np.testing.assert_array_equal(sn.read(tmp_path / "r.h5", dataset="accel")["accel"], block)


def test_time_stamps_give_the_nominal_rate_and_the_measured_one(tmp_path, y):
    # A 200 Hz device whose stamps average 199.995 Hz (lib/sample_rate.h).
    h5py = pytest.importorskip("h5py")
    with h5py.File(tmp_path / "t.h5", "w") as f:
        f.create_dataset("gyro", data=y[:, None])
        f.create_dataset("time", data=np.arange(y.size) / 199.995)
    signal = sn.read(tmp_path / "t.h5").signals["gyro"]
    assert signal.rate == 200.0
    assert abs(signal.measured_rate - 199.995) < 1e-9
    assert signal.rate_note == ""


def test_low_memory_oadev_equals_the_buffered_one(y):
    low = sn.oadev(y, RATE)
    fast = sn.oadev(y, RATE, low_memory=False)
    np.testing.assert_allclose(low.dev, fast.dev, rtol=1e-12)
    np.testing.assert_array_equal(low.alpha, fast.alpha)
    np.testing.assert_allclose(low.edf, fast.edf, rtol=1e-12)


def test_low_memory_oadev_adds_under_ten_percent_of_the_input():
    # In a fresh interpreter, so that its peak RSS is this call's: 2e7 samples
    # (160 MB); the checkpoints are 1/32 of the input, the windows a few MB.
    import subprocess
    import sys
    child = (
        "import resource, numpy as np, sensornoise as sn\n"
        "y = np.random.default_rng(1).standard_normal(2 * 10**7)\n"
        "base = int([l for l in open('/proc/self/status') if l.startswith('VmRSS')][0].split()[1])\n"
        "sn.oadev(y, 100.0)\n"
        "peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
        "print((peak - base) / (y.nbytes / 1024))\n")
    done = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, check=True)
    added = float(done.stdout)
    assert added < 0.10, f"oadev added {100 * added:.1f} % of the input"
