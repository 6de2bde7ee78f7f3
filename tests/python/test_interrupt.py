"""Ctrl-C stops a long call: SIGINT sent while the module computes (the GIL
released, every core busy) raises KeyboardInterrupt within a second or two,
not when the call would have ended (docs/python.md, "Interrupting a call").
Each case runs in its own interpreter, so that a signal that comes late can
only fail that case."""
import json
import os
import subprocess
import sys
import textwrap

import pytest

# Uninterrupted, the calls take 6 to 40 s on this 2-core machine (taus="all"
# is quadratic in the record length), so stopping within LATENCY_S shows the
# interruption, not the end of the work.
# (the data, made before the signal is armed; the call)
CASES = {
    "oadev_all_taus": ("rng.standard_normal(150_000)", "sn.oadev(y, 100.0, taus='all', threads=2)"),
    "mdev_all_taus": ("rng.standard_normal(200_000)", "sn.mdev(y, 100.0, taus='all')"),
    "fit_long_record": ("0.01 * rng.standard_normal(40_000_000)", "sn.fit(y, 100.0)"),
}
SIGNAL_AFTER_S = 0.7
LATENCY_S = 2.0

CHILD = textwrap.dedent("""
    import json, os, signal, sys, threading, time
    import numpy as np
    import sensornoise as sn
    rng = np.random.default_rng(1)
    y = {data}
    sent = []
    def interrupt():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)
    result = {}
    start = time.monotonic()
    threading.Timer({after}, interrupt).start()
    try:
        {call}
        result["outcome"] = "finished"
    except KeyboardInterrupt:
        result["outcome"] = "KeyboardInterrupt"
    end = time.monotonic()
    result["latency_s"] = end - sent[0] if sent else None
    result["total_s"] = end - start
    # The module is usable afterwards.
    result["after"] = float(sn.oadev(rng.standard_normal(4096), 100.0).dev[0]) > 0
    print(json.dumps(result))
""")


@pytest.mark.parametrize("name", sorted(CASES))
def test_sigint_stops_a_long_call(name):
    data, call = CASES[name]
    code = CHILD.replace("{after}", repr(SIGNAL_AFTER_S)).replace("{data}", data).replace("{call}", call)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                          env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["outcome"] == "KeyboardInterrupt", result
    assert result["latency_s"] is not None and result["latency_s"] < LATENCY_S, result
    assert result["after"], result
