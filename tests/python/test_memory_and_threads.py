"""Repeated calls leak nothing (reference counts and resident memory flat over
1000 calls), and calls from several Python threads run at once (the GIL is
released) and give the results of serial calls."""
import gc
import sys
import threading
import time

import numpy as np

import sensornoise as sn


def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return 0.0


def test_no_leak_over_a_thousand_calls():
    y = np.random.default_rng(4).standard_normal(20000)
    model = sn.Model.from_dict({"sample_rate_hz": 100, "channels": {"g/x": {"units": "rad/s",
                                                                             "white": {"density": 0.1}}}})
    refs = sys.getrefcount(y)

    def calls():
        sn.oadev(y, 100)
        sn.welch(y, 100)
        sn.validate(y, model, 100)
        sn.simulate(model, 10, 100)

    for _ in range(100):  # warm-up: allocator pools, first-use caches
        calls()
    gc.collect()
    before = rss_mb()
    for _ in range(1000):
        calls()
    gc.collect()
    grown = rss_mb() - before
    assert sys.getrefcount(y) == refs
    # A leak of one 20000-sample buffer per call would be 160 MB here.
    assert grown < 8.0, f"resident memory grew by {grown:.1f} MB over 1000 calls"


def test_threads_give_serial_results():
    rng = np.random.default_rng(8)
    inputs = [rng.standard_normal(300000) for _ in range(4)]
    serial = [sn.oadev(y, 100).dev for y in inputs]
    results = [None] * 4

    def work(k):
        results[k] = sn.oadev(inputs[k], 100, threads=1).dev

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(results, serial):
        np.testing.assert_array_equal(a, b)


def test_the_gil_is_released_during_a_long_call():
    y = np.random.default_rng(6).standard_normal(3 * 10 ** 7)
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=ticker)
    start = time.perf_counter()
    t.start()
    sn.oadev(y, 100, threads=1)
    end = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if start + 0.05 < x < end - 0.05]
    # With the GIL held the ticker would stall for the whole call.
    assert end - start > 0.2 and len(during) > 0.2 * (end - start - 0.1) / 0.001 * 0.5
