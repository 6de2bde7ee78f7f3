#!/usr/bin/python3
"""Hostile-input regression harness for the sensornoise command line.

One case per invocation:  hostile_probe.py --case NAME --exe PATH [--workdir DIR] [--keep]
Exit status: 0 pass, 1 fail, 77 skipped (h5py or numpy missing), 2 harness usage error.
`--list` prints the case names.  See tests/hostile/README.md.

Every case runs in its own fresh temporary folder (W, the commands' working directory); the
harness keeps its captured stdout/stderr beside it, never inside, so that the checks on W
("no PWNED file", "no leftover temporaries", "nothing written outside OUTDIR") see only what
the tool wrote.  Each check that fails is reported as "expected ...; got ..." and the case goes on
with its remaining checks, so one run shows every broken item.
"""
import argparse
import hashlib
import json
import subprocess
import os
import random
import re
import resource
import shutil
import signal
import sys
import tempfile
import threading
import time

try:
    import numpy as np
    import h5py
except ImportError as e:  # pragma: no cover - depends on the interpreter
    print(f"skipped: {e} (run with /usr/bin/python3, which has numpy and h5py)")
    sys.exit(77)

CRASH_OK = {129, 130, 143}   # shell-style codes of the signals we send ourselves
GLOG_RE = re.compile(r"^[WEIF]\d{4}")
TEMP_FILE_RE = re.compile(r"^\..*\.tmp-")
TEMP_DIR_RE = re.compile(r"^\.report-tmp-")
MB = 1 << 20
VERBOSE = False


# ----------------------------------------------------------------------------------------------
# Small assertion library
# ----------------------------------------------------------------------------------------------
class CaseAbort(Exception):
    """The case cannot go on (a prerequisite failed or the case budget is spent)."""


class Result:
    def __init__(self, argv, rc, stdout, stderr, elapsed, maxrss_kb, timed_out, signaled):
        self.argv, self.rc, self.stdout, self.stderr = argv, rc, stdout, stderr
        self.elapsed, self.maxrss_kb, self.timed_out, self.signaled = elapsed, maxrss_kb, timed_out, signaled

    @property
    def stderr_lines(self):
        return [l for l in self.stderr.split("\n") if l != ""]

    def describe(self):
        err = self.stderr if len(self.stderr) < 600 else self.stderr[:600] + f"... ({len(self.stderr)} bytes)"
        how = "timed out" if self.timed_out else (f"killed by signal {self.rc - 128}" if self.signaled else f"exit {self.rc}")
        return f"{how} after {self.elapsed:.1f} s, peak RSS {self.maxrss_kb / 1024:.0f} MB, stderr: {err.strip()!r}"


class Case:
    def __init__(self, name, exe, root, budget):
        self.name, self.exe, self.root = name, exe, root
        self.w = os.path.join(root, "w")      # the commands' working directory
        self.io = os.path.join(root, "io")    # harness captures, outside W
        os.makedirs(self.w)
        os.makedirs(self.io)
        self.failures = []
        self.checks = 0
        self.deadline = time.monotonic() + budget
        self.tag = f"SN_HOSTILE_{os.getpid()}_{name}"
        self._n = 0
        self.cwd_before = self.files_matching(r"PWNED", os.getcwd())

    # -- reporting ------------------------------------------------------------------------------
    def check(self, cond, what, expected, got):
        self.checks += 1
        if isinstance(got, str) and "\n" in got:
            got = repr(got)
        if not cond:
            self.failures.append(f"{what}: expected {expected}; got {got}")
            print(f"  FAIL {what}: expected {expected}; got {got}", flush=True)
        return bool(cond)

    def note(self, msg):
        print(f"  .. {msg}", flush=True)

    def p(self, *parts):
        return os.path.join(self.w, *parts)

    # -- running the tool -----------------------------------------------------------------------
    def start(self, args, env=None, fsize=None, as_limit=None, stdout="capture", cwd=None):
        """Starts the tool (args without the executable); returns a handle for wait()."""
        self._n += 1
        out_path = os.path.join(self.io, f"{self._n}.out")
        err_path = os.path.join(self.io, f"{self._n}.err")
        argv = [self.exe] + [str(a) for a in args]
        full_env = dict(os.environ if env is None else env)
        full_env[self.tag] = "1"
        full_env.setdefault("LC_ALL", "C")
        err_f = open(err_path, "wb")
        if stdout == "capture":
            out_f = open(out_path, "wb")
        elif stdout == "full":
            out_f = open("/dev/full", "wb")
        else:
            out_f = None

        def pre():
            if fsize is not None:
                signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
                resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
            if as_limit is not None:
                resource.setrlimit(resource.RLIMIT_AS, (as_limit, as_limit))
            if stdout == "closed":
                os.close(1)

        proc = subprocess.Popen(argv, cwd=cwd or self.w, env=full_env, stdin=subprocess.DEVNULL,
                                stdout=out_f if out_f else None, stderr=err_f, preexec_fn=pre,
                                start_new_session=True)
        err_f.close()
        if out_f:
            out_f.close()
        return {"proc": proc, "argv": argv, "t0": time.monotonic(), "out": out_path, "err": err_path,
                "stdout": stdout}

    def wait(self, h, timeout=60):
        remaining = self.deadline - time.monotonic()
        limit = h["t0"] + min(timeout, max(remaining, 0.5))
        pid, status, ru = 0, 0, None
        timed_out = False
        while True:
            pid, status, ru = os.wait4(h["proc"].pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > limit:
                timed_out = True
                try:
                    os.killpg(h["proc"].pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                pid, status, ru = os.wait4(h["proc"].pid, 0)
                break
            time.sleep(0.01)
        h["proc"].returncode = 0  # reaped by us; keep Popen from trying again
        elapsed = time.monotonic() - h["t0"]
        signaled = os.WIFSIGNALED(status)
        rc = 128 + os.WTERMSIG(status) if signaled else os.WEXITSTATUS(status)
        read = lambda p: open(p, "rb").read().decode("utf-8", "replace") if os.path.exists(p) else ""
        r = Result(h["argv"], rc, read(h["out"]) if h["stdout"] == "capture" else "", read(h["err"]),
                   elapsed, ru.ru_maxrss, timed_out, signaled)
        if VERBOSE:
            print(f"  $ {self.cmd(r)}\n      {r.describe()}", flush=True)
        self._common_checks(r, timeout)
        if timed_out and remaining < timeout:
            self.check(False, "case budget", "the case to finish within its budget",
                       f"budget spent while running {self.cmd(r)}")
            raise CaseAbort("case budget spent")
        return r

    def run(self, args, timeout=60, **kw):
        return self.wait(self.start(args, **kw), timeout)

    def cmd(self, r):
        return " ".join(repr(a) if (not a or any(c in a for c in " '`\"\n;")) else a
                        for a in [os.path.basename(r.argv[0])] + r.argv[1:])[:300]

    def _common_checks(self, r, timeout):
        c = self.cmd(r)
        self.check(not r.timed_out, f"[{c}] time", f"to end within {timeout} s", r.describe())
        self.check(r.rc < 128 or r.rc in CRASH_OK or r.timed_out, f"[{c}] crash",
                   "no crash exit (>= 128 other than our own signals)", r.describe())
        diag = [l for l in r.stderr.split("\n") if "HDF5-DIAG" in l]
        self.check(not diag, f"[{c}] HDF5-DIAG", "no HDF5-DIAG lines on stderr", f"{len(diag)}: {diag[:1]}")
        glog = [l for l in r.stderr.split("\n") if GLOG_RE.match(l)]
        self.check(not glog, f"[{c}] glog", "no glog lines (W/E/I/F + 4 digits) on stderr",
                   f"{len(glog)}: {glog[:1]}")

    # -- expectations on one result -------------------------------------------------------------
    def expect(self, r, code, what=None, one_line=True):
        """exit code `code` (an int or a set); when non-zero, exactly one stderr line."""
        c = what or self.cmd(r)
        codes = code if isinstance(code, (set, frozenset, tuple, list)) else {code}
        ok = self.check(r.rc in codes and not r.timed_out, f"[{c}] exit code",
                        f"exit {'/'.join(map(str, sorted(codes)))}", r.describe())
        if r.rc != 0 and one_line and not r.timed_out:
            n = len(r.stderr_lines)
            self.check(n == 1, f"[{c}] stderr", "exactly one stderr line on failure",
                       f"{n} lines: {r.stderr[:300]!r}")
        return ok

    def expect_ok(self, r, what=None):
        return self.expect(r, 0, what)

    def require_ok(self, r, what):
        """A prerequisite step: the case cannot go on without it."""
        if not self.check(r.rc == 0 and not r.timed_out, f"prerequisite {what}", "exit 0", r.describe()):
            raise CaseAbort(f"prerequisite failed: {what}")

    def expect_message(self, r, pattern, what, flags=re.I):
        self.check(re.search(pattern, r.stderr, flags) is not None, f"[{self.cmd(r)}] message",
                   f"{what} (/{pattern}/)", repr(r.stderr.strip()[:300]))

    def expect_no_message(self, r, pattern, what, flags=re.I):
        self.check(re.search(pattern, r.stderr, flags) is None, f"[{self.cmd(r)}] message",
                   f"{what} (no /{pattern}/)", repr(r.stderr.strip()[:300]))

    # -- expectations on the working folder ------------------------------------------------------
    def walk(self, top=None):
        top = top or self.w
        for d, dirs, files in os.walk(top):
            for n in dirs + files:
                yield os.path.join(d, n), n, n in dirs

    def expect_no_temporaries(self, when=""):
        left = [os.path.relpath(p, self.w) for p, n, isdir in self.walk()
                if (not isdir and TEMP_FILE_RE.match(n)) or (isdir and TEMP_DIR_RE.match(n))]
        self.check(not left, f"temporaries{(' ' + when) if when else ''}",
                   "no leftover .*.tmp-* files or .report-tmp-* folders", left[:5])

    def files_matching(self, pattern, top):
        """Files under top whose name matches; other cases' folders (hostile-*) are not searched,
        so cases running side by side under ctest -j do not see each other's findings."""
        found = set()
        for d, dirs, files in os.walk(top):
            dirs[:] = [n for n in dirs if not n.startswith("hostile-") or os.path.join(d, n) == self.root]
            found |= {os.path.join(d, n) for n in dirs + files if re.match(pattern, n)}
        return found

    def expect_no_file_matching(self, pattern, what):
        """None in W; none new in the harness's own working directory (other cases' kept
        folders may sit there, so only files that appeared during this case count)."""
        found = self.files_matching(pattern, self.w) | (self.files_matching(pattern, os.getcwd()) - self.cwd_before)
        self.check(not found, what, f"no file matching {pattern}", sorted(found)[:5])

    def listing(self, top=None):
        top = top or self.w
        return {os.path.relpath(p, top) for p, _, _ in self.walk(top)}

    # -- fixtures ---------------------------------------------------------------------------------
    def simulate(self, name="rec.h5", duration=2000, extra=(), timeout=60):
        r = self.run(["simulate", "--preset", "table1", "--duration", duration, "-o", name, "--quiet", *extra],
                     timeout=timeout)
        self.require_ok(r, f"simulate {name}")
        return self.p(name)

    def fit_params(self, rec="rec.h5", name="params.yaml"):
        r = self.run(["fit", rec, "-o", name, "--quiet"])
        self.require_ok(r, f"fit {rec}")
        return self.p(name)


def write_rec(path, data=None, n=20000, rate=100.0, units="rad/s", axes="x,y,z", name="gyro",
              root_attrs=None, ds_attrs=None, seed=1, libver=None, **ds_kw):
    """A small recording written with h5py: /<name> of shape (n, 3), white noise."""
    if data is None:
        data = 0.01 * np.random.default_rng(seed).standard_normal((n, 3))
    with h5py.File(path, "w", libver=libver) as f:
        if rate is not None:
            f.attrs["sample_rate_hz"] = rate
        for k, v in (root_attrs or {}).items():
            f.attrs[k] = v
        d = f.create_dataset(name, data=data, **ds_kw)
        if units is not None:
            d.attrs["units"] = units
        if axes is not None:
            d.attrs["axes"] = axes
        for k, v in (ds_attrs or {}).items():
            d.attrs[k] = v
    return path


def sha(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def write_csv(path, n=20000, rate=100.0, header="time,x,y,z", seed=2, bom=False):
    rng = np.random.default_rng(seed)
    rows = [header]
    for i in range(n):
        x, y, z = 0.01 * rng.standard_normal(3)
        rows.append(f"{i / rate:.6f},{x:.9g},{y:.9g},{z:.9g}")
    with open(path, "w", encoding="utf-8-sig" if bom else "utf-8") as f:
        f.write("\n".join(rows) + "\n")
    return path


def chunk_offset(path, dset="gyro"):
    """File offset and size of the first stored chunk (or the contiguous block) of a dataset."""
    with h5py.File(path, "r") as f:
        d = f[dset]
        if d.chunks:
            info = d.id.get_chunk_info(0)
            return info.byte_offset, info.size
        return d.id.get_offset(), d.id.get_storage_size()


def flip_byte(path, offset, mask=0xFF):
    with open(path, "r+b") as f:
        f.seek(offset)
        b = f.read(1)
        f.seek(offset)
        f.write(bytes([b[0] ^ mask]))


MODEL_YAML = """sample_rate_hz: {rate}
channels:
  gyro/x:
    units: rad/s
    white: {{density: {white}}}
    gauss_markov:
      - {{sigma: 0.1, {tau_key}: {tau}}}
"""


def model_yaml(path, rate=100, white="0.01", tau="100", tau_key="tau_c_s", extra=""):
    with open(path, "w") as f:
        f.write(MODEL_YAML.format(rate=rate, white=white, tau=tau, tau_key=tau_key) + extra)
    return path


# ----------------------------------------------------------------------------------------------
# The cases
# ----------------------------------------------------------------------------------------------
def case_backquote_units(c):
    """Shell metacharacters in attributes and OUTDIR never reach a shell."""
    variants = [("units", {"units": "rad/s`touch PWNED`"}, "out"),
                ("axes", {"axes": "x`touch PWNED_AXES`,y,z`touch PWNED_AXES2`"}, "out"),
                ("outdir", {}, "out`touch PWNED2`")]
    for label, attrs, outdir in variants:
        rec = c.simulate(f"rec_{label}.h5")
        with h5py.File(rec, "r+") as f:
            for k, v in attrs.items():
                f["gyro"].attrs[k] = v
        out = f"{outdir}_{label}" if label != "outdir" else outdir
        c.expect_ok(c.run(["run", f"rec_{label}.h5", "-o", out, "--quiet"]), f"{label}: run")
        c.expect_ok(c.run(["report", out, "--quiet"]), f"{label}: report")
    c.expect_no_file_matching(r"PWNED", "command injection")
    c.expect_no_temporaries()


def case_demo_outdir_quote(c):
    """Quotes in the demo OUTDIR: no injection, and the simulated recording stays inside OUTDIR."""
    for outdir in ["it's", "x'; touch PWNED; echo '"]:
        before = c.listing()
        r = c.run(["run", "--demo", "--demo-duration", 2000, "-o", outdir, "--quiet"])
        c.expect_ok(r, f"run --demo -o {outdir!r}")
        after = c.listing()
        outside = sorted(p for p in after - before if p != outdir and not p.startswith(outdir + os.sep))
        c.check(not outside, f"demo -o {outdir!r}: files outside OUTDIR", "nothing new outside OUTDIR", outside[:5])
        stray = [p for p, n, _ in c.walk() if n.endswith(".h5")]
        c.check(not stray, f"demo -o {outdir!r}: recording", "no .h5 left without --keep-recording", stray[:5])
    c.expect_no_file_matching(r"PWNED", "command injection")
    c.expect_no_temporaries()


WRITE_FAIL_RE = r"writ|space|disk|file size|too large|quota|full"


def case_full_disk_simulate(c):
    r = c.run(["simulate", "--preset", "table1", "--duration", 20000, "-o", "big.h5", "--quiet"], fsize=64 << 10)
    c.expect(r, 3)
    c.expect_message(r, WRITE_FAIL_RE, "the line names the write failure")
    c.check(not os.path.exists(c.p("big.h5")), "output file", "no big.h5 after a failed write", "big.h5 exists")
    c.expect_no_temporaries()


def case_full_disk_import(c):
    write_csv(c.p("log.csv"), n=100000)
    r = c.run(["import", "log.csv", "--units", "rad/s", "-o", "log.h5", "--quiet"], fsize=64 << 10)
    c.expect(r, 3)
    c.expect_message(r, WRITE_FAIL_RE, "the line names the write failure")
    c.check(not os.path.exists(c.p("log.h5")), "output file", "no log.h5 after a failed write", "log.h5 exists")
    c.expect_no_temporaries()


def case_extreme_rate(c):
    for label, rate in [("1e200", 1e200), ("4.6e-310", 4.6e-310), ("0", 0.0), ("-1", -1.0),
                        ("nan", float("nan")), ("inf", float("inf"))]:
        name = f"rate_{label}.h5"
        write_rec(c.p(name), rate=rate)
        for args in (["info", name], ["fit", name, "-o", f"p_{label}.yaml"], ["run", name, "-o", f"out_{label}"]):
            r = c.run(args + ["--quiet"], timeout=20)
            c.expect(r, 3, f"rate {label}: {args[0]}")
    c.expect_no_temporaries()


def case_worker_bad_alloc(c):
    r = c.run(["simulate", "--preset", "table1", "--rate", 1000, "--duration", 20000, "--no-truth",
               "-o", "big.h5", "--quiet"], timeout=50)
    c.require_ok(r, "simulate 3 x 2e7 samples")
    # The brief's 1.5 GB is not enough to make today's build run out of memory (it completes with a
    # peak RSS of ~720 MB in 30 s), so the limit is 0.75 GB: the two workers' buffers (2 x 320 MB)
    # plus the rest cannot fit, and a worker's allocation fails.
    r = c.run(["run", "big.h5", "--jobs", 2, "--max-memory", 16, "-o", "out", "--quiet"],
              as_limit=int(0.75 * (1 << 30)), timeout=50)
    c.check(r.rc not in (134, 139), "run under RLIMIT_AS 0.75 GB: abort", "never 134/139", r.describe())
    c.expect(r, 3, "run under RLIMIT_AS 0.75 GB")
    c.expect_message(r, r"memory|alloc", "a clean out-of-memory message")
    c.expect_message(r, r"big\.h5", "the message names the file")
    c.expect_no_temporaries()


def case_concurrent_outputs(c):
    seeds = (11, 12)
    solo = {}
    for s in seeds:
        c.simulate(f"solo_{s}.h5", extra=["--seed", s])
        with h5py.File(c.p(f"solo_{s}.h5"), "r") as f:
            solo[s] = f["gyro"][...]
    for k in range(5):
        name = f"same_{k}.h5"
        hs = [c.start(["simulate", "--preset", "table1", "--duration", 2000, "--seed", s, "-o", name, "--quiet"])
              for s in seeds]
        rs = [c.wait(h) for h in hs]
        codes = sorted(r.rc for r in rs)
        c.check(codes == [0, 3], f"simulate race {k}: exit codes", "one 0 and one 3",
                [r.describe() for r in rs])
        for r in rs:
            if r.rc == 3:
                c.check(len(r.stderr_lines) == 1, f"simulate race {k}: loser stderr", "one line", repr(r.stderr[:300]))
        winners = [s for s, r in zip(seeds, rs) if r.rc == 0]
        if winners and os.path.exists(c.p(name)):
            # With one winner the file must be its; if both claimed success, at least one whole run's.
            try:
                with h5py.File(c.p(name), "r") as f:
                    seed_attr = f.attrs.get("seed")
                    data = f["gyro"][...]
                same = {s: bool(np.array_equal(data, solo[s])) for s in winners}
                c.check(any(seed_attr == s and same[s] for s in winners), f"simulate race {k}: file content",
                        f"the file written by the winner ({' or '.join(f'seed {s}' for s in winners)})",
                        f"seed attribute {seed_attr}, data equal to the solo run of seed: {same}")
            except Exception as e:  # noqa: BLE001 - a damaged file is a finding
                c.check(False, f"simulate race {k}: file content", "a readable recording", repr(e))
    for s in ("A", "B"):
        c.simulate(f"rec{s}.h5", duration=1000, extra=["--seed", 20 + ord(s)])
    for k in range(5):
        out = f"out_{k}"
        hs = [c.start(["run", f"rec{s}.h5", "-o", out, "--quiet"]) for s in ("A", "B")]
        rs = [c.wait(h) for h in hs]
        codes = sorted(r.rc for r in rs)
        c.check(codes == [0, 3], f"run race {k}: exit codes", "one 0 and one 3", [r.describe() for r in rs])
        for r in rs:
            if r.rc == 3:
                c.check(len(r.stderr_lines) == 1, f"run race {k}: loser stderr", "one line", repr(r.stderr[:300]))
        try:
            res = json.load(open(c.p(out, "results.json")))
            path = os.path.basename(res["recording"]["path"])
            md = open(c.p(out, "report.md")).read()
            html = open(c.p(out, "report.html"), errors="replace").read()
            other = "recB.h5" if path == "recA.h5" else "recA.h5"
            c.check(path in md.split("\n")[0] and other not in md and other not in html,
                    f"run race {k}: consistency", f"results.json and the reports of one run ({path})",
                    f"report.md title {md.split(chr(10))[0]!r}, mentions {other}: {other in md}, html mentions it: {other in html}")
        except (OSError, ValueError, KeyError) as e:
            c.check(False, f"run race {k}: outputs", "results.json, report.md, report.html of the winner", repr(e))
    c.expect_no_temporaries()


def case_output_is_input(c):
    c.simulate("rec.h5")
    c.fit_params("rec.h5", "p.yaml")
    model_yaml(c.p("m.yaml"))
    pristine = {n: open(c.p(n), "rb").read() for n in ("rec.h5", "p.yaml", "m.yaml")}

    def reset():
        """Every step starts from the original inputs (a failed step may have replaced one)."""
        for n in ("hard.h5", "soft.h5"):
            if os.path.lexists(c.p(n)):
                os.remove(c.p(n))
        for n, data in pristine.items():
            if os.path.lexists(c.p(n)):
                os.remove(c.p(n))
            open(c.p(n), "wb").write(data)
        os.link(c.p("rec.h5"), c.p("hard.h5"))
        os.symlink("rec.h5", c.p("soft.h5"))

    def same(n, label):
        now = open(c.p(n), "rb").read() if os.path.exists(c.p(n)) else None
        c.check(now == pristine[n], f"{label}: {n}", "byte-identical to before",
                "missing" if now is None else f"changed ({len(now)} bytes, was {len(pristine[n])}, starts {now[:20]!r})")

    for out in ("rec.h5", "./rec.h5", "hard.h5", "soft.h5", c.p("rec.h5")):
        reset()
        r = c.run(["analyze", "rec.h5", "-o", out, "--force", "--quiet"])
        c.expect(r, 3, f"analyze rec.h5 -o {out}")
        same("rec.h5", f"analyze -o {out}")
    for out, n in (("rec.h5", "rec.h5"), ("./rec.h5", "rec.h5"), ("hard.h5", "rec.h5"), ("p.yaml", "p.yaml"),
                   ("./p.yaml", "p.yaml")):
        reset()
        r = c.run(["validate", "rec.h5", "--params", "p.yaml", "-o", out, "--force", "--quiet"])
        c.expect(r, 3, f"validate -o {out}")
        same(n, f"validate -o {out}")
    for out in ("p.yaml", "./p.yaml"):
        reset()
        r = c.run(["export", "p.yaml", "--format", "json", "-o", out, "--force", "--quiet"])
        c.expect(r, 3, f"export -o {out}")
        same("p.yaml", f"export -o {out}")
    for out in ("m.yaml", "./m.yaml"):
        reset()
        r = c.run(["simulate", "--model", "m.yaml", "--duration", 100, "-o", out, "--force", "--quiet"])
        c.expect(r, 3, f"simulate --model m.yaml -o {out}")
        same("m.yaml", f"simulate -o {out}")
    reset()
    os.makedirs(c.p("out"))
    mine = {"params.yaml": "# my own hand-written parameters\nchannels: {}\n",
            "report.html": "<html><body>my own report</body></html>\n"}
    for n, t in mine.items():
        open(c.p("out", n), "w").write(t)
    r = c.run(["run", "rec.h5", "-o", "out", "--quiet"])
    c.expect(r, 3, "run into an OUTDIR holding the user's params.yaml and report.html")
    for n, t in mine.items():
        now = open(c.p("out", n)).read() if os.path.exists(c.p("out", n)) else None
        c.check(now == t, f"run without --force: out/{n}", "untouched", "changed" if now is not None else "deleted")
    c.expect_no_temporaries()


def case_full_disk_figures(c):
    """A report cut short by a full disk leaves no empty or truncated figure."""
    c.simulate("rec.h5")
    c.require_ok(c.run(["run", "rec.h5", "-o", "out", "--quiet"]), "run rec.h5 -o out")
    figs = c.p("out", "figures")
    sizes = sorted(os.path.getsize(os.path.join(figs, n)) for n in os.listdir(figs))
    c.note(f"figure sizes {sizes[0] // 1000}-{sizes[-1] // 1000} KB")
    # 200 KB (the brief's figure) lands after the figures of this recording; 100 KB lands inside
    # the larger ones. The last step starts without figures/, so every figure is written anew.
    for limit, fresh in ((200 * 1000, False), (100 * 1000, False), (100 * 1000, True)):
        label = f"report under RLIMIT_FSIZE {limit // 1000} KB{' without figures/' if fresh else ''}"
        if fresh:
            shutil.rmtree(figs, ignore_errors=True)
        r = c.run(["report", "out", "--quiet"], fsize=limit)
        c.expect(r, 3, label)
        names = sorted(os.listdir(figs)) if os.path.isdir(figs) else []
        bad = []
        for n in names:
            data = open(os.path.join(figs, n), "rb").read()
            if n.endswith(".png") and (len(data) == 0 or not data.endswith(b"IEND\xaeB`\x82")):
                bad.append(f"{n} ({len(data)} bytes, no IEND)")
            if n.endswith(".svg") and (len(data) == 0 or not data.rstrip().endswith(b"</svg>")):
                bad.append(f"{n} ({len(data)} bytes, no </svg>)")
        c.check(not bad, f"figures after the {label}", "no empty or truncated .png/.svg", bad[:6])
        c.expect_no_temporaries(f"after the {label}")


def case_stdout_errors(c):
    c.simulate("rec.h5")
    c.fit_params("rec.h5", "p.yaml")
    cmds = {"export": ["export", "p.yaml", "--format", "json"], "info": ["info", "rec.h5"],
            "validate": ["validate", "rec.h5", "--params", "p.yaml"]}
    for label, args in cmds.items():
        r = c.run(args, stdout="full")
        c.expect(r, 3, f"{label} > /dev/full")
        r = c.run(args, stdout="closed")
        c.expect(r, 3, f"{label} >&-", one_line=False)
    c.expect_no_temporaries()


def case_checksums(c):
    rec = c.simulate("rec.h5")
    with open(rec, "rb") as f:
        head = f.read(16)
    c.check(head[:8] == b"\x89HDF\r\n\x1a\n", "signature", "the HDF5 signature at offset 0", head[:8])
    c.check(head[8] >= 2, "superblock version", ">= 2", head[8])
    with h5py.File(rec, "r") as f:
        data_sets = []
        f.visititems(lambda n, o: data_sets.append((n, o.fletcher32)) if isinstance(o, h5py.Dataset) else None)
    unprotected = [n for n, fl in data_sets if not fl]
    c.check(not unprotected, "Fletcher-32", "every dataset with the Fletcher-32 filter", f"without: {unprotected}")
    r = c.run(["info", "rec.h5"])
    c.expect_ok(r, "info rec.h5")
    c.check(re.search(r"checksum", r.stdout, re.I), "info rec.h5: checksum line", "a line saying it is checksummed",
            r.stdout[:200])
    shutil.copy(rec, c.p("flip.h5"))
    off, size = chunk_offset(c.p("flip.h5"))
    flip_byte(c.p("flip.h5"), off + size // 2)
    for args in (["info", "flip.h5"], ["analyze", "flip.h5", "-o", "a.json"]):
        r = c.run(args + ["--quiet"])
        c.expect(r, 3, f"{args[0]} on a flipped data byte")
        c.expect_message(r, r"checksum", "the line says checksum")
    write_rec(c.p("plain.h5"))
    r = c.run(["info", "plain.h5"])
    c.expect_ok(r, "info on an h5py file without checksums")
    lines = [l for l in r.stdout.split("\n") if re.search(r"checksum", l, re.I)]
    c.check(any(re.search(r"\b(not|no|without|none|off|unprotected)\b", l, re.I) for l in lines),
            "info plain.h5: checksum line", "a line saying it is not checksummed", lines[:2] or r.stdout[:200])
    c.expect_no_temporaries()


def case_huge_attribute(c):
    write_rec(c.p("huge.h5"), units="r" * (10 * MB), libver="latest")
    r = c.run(["run", "huge.h5", "-o", "out", "--quiet"], timeout=5)
    c.expect(r, 3, "run with a 10 MB units attribute")
    c.check(len(r.stderr) < 4096, "stderr size", "a short error line (< 4 KB)", f"{len(r.stderr)} bytes")
    big = [(os.path.relpath(p, c.w), os.path.getsize(p)) for p, n, d in c.walk(c.p("out"))
           if not d and os.path.getsize(p) >= 5 * MB] if os.path.isdir(c.p("out")) else []
    c.check(not big, "output folder", "no file of 5 MB or more in out/", big[:3])
    c.expect_no_temporaries()


def case_declared_size(c):
    for layout, kw in (("chunked", {"chunks": (65536, 3)}), ("contiguous", {})):
        name = f"{layout}.h5"
        with h5py.File(c.p(name), "w") as f:
            f.attrs["sample_rate_hz"] = 100.0
            d = f.create_dataset("gyro", shape=(2 ** 31, 3), dtype="f8", **kw)
            d.attrs["units"] = "rad/s"
            d.attrs["axes"] = "x,y,z"
        c.note(f"{name}: {os.path.getsize(c.p(name))} bytes on disk")
        r = c.run(["info", name, "--quiet"], timeout=5)
        c.expect(r, 3, f"info on a declared (2^31, 3) {layout} dataset")
        c.check(r.maxrss_kb < 500 * 1024, f"info {layout}: peak RSS", "< 500 MB", f"{r.maxrss_kb / 1024:.0f} MB")
    c.simulate("rec.h5", extra=["--rate", 1000, "--no-truth"])
    # analyze streams a recording whose channels do not fit (docs/streaming.md) ...
    r = c.run(["analyze", "rec.h5", "--max-memory", 0.01, "-o", "a.json", "--quiet"])
    c.expect(r, 0, "analyze --max-memory 0.01 on 3 x 2e6 samples (streamed)")
    c.check(r.maxrss_kb < 300 * 1024, "analyze streamed: peak RSS", "< 300 MB", f"{r.maxrss_kb / 1024:.0f} MB")
    # ... fit of a recording holds whole channels and refuses, with the numbers.
    r = c.run(["fit", "rec.h5", "--max-memory", 0.01, "-o", "p.yaml", "--quiet"])
    c.expect(r, 3, "fit --max-memory 0.01 on 3 x 2e6 samples")
    c.expect_message(r, r"\d.*(B|bytes)\b.*\d|\d.*\d.*(B|bytes)\b", "the line names the sizes", flags=0)
    c.expect_no_temporaries()


def case_csv_no_newlines(c):
    with open(c.p("flat.csv"), "w") as f:
        f.write("time,x,y,z," + ",".join(["0.0123456789"] * (20 * MB // 13)))
    r = c.run(["import", "flat.csv", "--units", "rad/s", "-o", "flat.h5", "--quiet"], timeout=10)
    c.expect(r, 3, "import of a 20 MB CSV without newlines")
    c.check(r.maxrss_kb < 300 * 1024, "import: peak RSS", "< 300 MB", f"{r.maxrss_kb / 1024:.0f} MB")
    c.expect_no_temporaries()


def case_corrupted_metadata_cost(c):
    rec = c.simulate("rec.h5")
    pristine = open(rec, "rb").read()
    c.note(f"recording of {len(pristine) / MB:.1f} MB")
    for v in range(20):
        rng = random.Random(1000 + v)
        data = bytearray(pristine)
        for _ in range(30):
            data[rng.randrange(4096)] ^= rng.randrange(1, 256)
        name = f"bad_{v:02d}.h5"
        open(c.p(name), "wb").write(bytes(data))
        for args in (["info", name], ["analyze", name, "-o", f"a_{v:02d}.json"]):
            r = c.run(args + ["--quiet", "--jobs", 1] if args[0] == "analyze" else args + ["--quiet"], timeout=10)
            c.expect(r, {0, 3}, f"variant {v}: {args[0]}")
            c.check(r.maxrss_kb < 1024 * 1024, f"variant {v}: {args[0]} peak RSS", "< 1 GB",
                    f"{r.maxrss_kb / 1024:.0f} MB")
        os.remove(c.p(name))
    c.expect_no_temporaries()


def live_tagged_processes(tag):
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            env = open(f"/proc/{pid}/environ", "rb").read()
            if (tag + "=").encode() in env:
                found.append(open(f"/proc/{pid}/cmdline", "rb").read().replace(b"\0", b" ").decode()[:120])
        except OSError:
            pass
    return found


def case_signals(c):
    """SIGINT/SIGTERM/SIGHUP during run and simulate: right code, one line, nothing left behind."""
    # The run must last ~5 s for the signals to land inside it: calibrate the recording's length.
    duration, took = 3000, 0.0
    for attempt in range(3):
        c.simulate("rec.h5", duration=duration, extra=["--force"])
        t0 = time.monotonic()
        c.require_ok(c.run(["run", "rec.h5", "-o", f"calib_{attempt}", "--quiet"]), "calibration run")
        took = time.monotonic() - t0
        c.note(f"an uninterrupted run on {duration} s of data takes {took:.1f} s")
        if took >= 4.5 or duration >= 40000:
            break
        duration = min(40000, int(duration * 5.5 / max(took, 0.3)))
    for sig, frac, code in ((signal.SIGINT, 0.2, 130), (signal.SIGINT, 0.4, 130), (signal.SIGINT, 0.6, 130),
                            (signal.SIGTERM, 0.4, 143), (signal.SIGHUP, 0.4, 129)):
        after = frac * took
        label = f"{signal.Signals(sig).name} after {after:.1f} s"
        out = f"out_{signal.Signals(sig).name}_{int(frac * 100)}"
        h = c.start(["run", "rec.h5", "-o", out, "--quiet"])
        time.sleep(after)
        # WNOWAIT: only look; wait() reaps it and takes its rusage
        ended_before = os.waitid(os.P_PID, h["proc"].pid, os.WEXITED | os.WNOHANG | os.WNOWAIT) is not None
        try:
            os.kill(h["proc"].pid, sig)
        except ProcessLookupError:
            pass
        r = c.wait(h)
        if ended_before:
            c.note(f"the run had already ended when {label} was due (the machine is faster than calibrated)")
        c.expect(r, code, f"run, {label}")
        c.expect_no_temporaries(f"after {label}")
        time.sleep(1)
        left = live_tagged_processes(c.tag)
        c.check(not left, f"processes after {label}", "no gnuplot (or other child) left", left[:3])
        c.expect_ok(c.run(["run", "rec.h5", "-o", out, "--quiet"]), f"plain re-run after {label}")
    h = c.start(["simulate", "--preset", "table1", "--duration", 200000, "-o", "long.h5", "--quiet"])
    time.sleep(1)
    os.kill(h["proc"].pid, signal.SIGINT)
    r = c.wait(h)
    c.expect(r, 130, "simulate, SIGINT after 1 s")
    c.check(not os.path.exists(c.p("long.h5")), "interrupted simulate", "no long.h5", "long.h5 exists")
    c.expect_no_temporaries("after the interrupted simulate")


def case_rerun_after_interrupt(c):
    c.simulate("rec.h5")
    os.makedirs(c.p("nobin"))
    env = dict(os.environ, PATH=c.p("nobin"))
    r = c.run(["run", "rec.h5", "-o", "out", "--quiet"], env=env)
    c.expect(r, 3, "run with a PATH lacking gnuplot")
    c.expect_no_temporaries("after the failed report")
    c.expect_ok(c.run(["run", "rec.h5", "-o", "out", "--quiet"]), "plain re-run with gnuplot (no --force)")
    c.expect_no_temporaries()


def case_data_exit_codes(c):
    rng = np.random.default_rng(5)
    write_rec(c.p("huge_vals.h5"), data=1e300 * (1 + 0.01 * rng.standard_normal((20000, 3))))
    for args in (["analyze", "huge_vals.h5", "-o", "a.json"], ["run", "huge_vals.h5", "-o", "out"]):
        c.expect(c.run(args + ["--quiet"]), 3, f"{args[0]} on samples near 1e300")
    c.simulate("rec.h5", duration=500)
    model_yaml(c.p("good.yaml"))
    c.require_ok(c.run(["simulate", "--model", "good.yaml", "--duration", 100, "-o", "good.h5", "--quiet"]),
                 "control: simulate --model with tau_c_s 100")
    c.require_ok(c.run(["validate", "rec.h5", "--params", "good.yaml", "--quiet"]),
                 "control: validate --params with tau_c_s 100")
    model_yaml(c.p("tau.yaml"), tau="1e308")
    c.expect(c.run(["validate", "rec.h5", "--params", "tau.yaml", "--quiet"]), 3, "validate --params tau_c_s 1e308")
    c.expect(c.run(["simulate", "--model", "tau.yaml", "--duration", 100, "-o", "t.h5", "--quiet"]), 3,
             "simulate --model tau_c_s 1e308")
    model_yaml(c.p("rate0.yaml"), rate=0)
    r = c.run(["simulate", "--model", "rate0.yaml", "--duration", 100, "-o", "r0.h5", "--quiet"])
    c.expect(r, 3, "simulate --model with sample_rate_hz 0")
    c.expect_no_message(r, r"--rate", "the line does not point at --rate")
    c.expect_no_temporaries()


def case_one_stderr_line(c):
    rng = np.random.default_rng(7)
    path = c.p("twochan.h5")
    with h5py.File(path, "w") as f:
        f.attrs["sample_rate_hz"] = 100.0
        for name, units in (("gyro", "rad/s"), ("accel", "m/s^2")):
            d = f.create_dataset(name, data=0.01 * rng.standard_normal((200000, 3)), chunks=(8192, 3),
                                 compression="gzip")
            d.attrs["units"], d.attrs["axes"] = units, "x,y,z"
    off, size = chunk_offset(path, "accel")
    with open(path, "r+b") as f:
        f.seek(off + 8)
        f.write(b"\x00garbage" * max(1, (size - 16) // 8))
    for args in (["analyze", "twochan.h5", "-o", "a.json"], ["run", "twochan.h5", "-o", "out"]):
        r = c.run(args + ["--jobs", 2, "--quiet"])
        c.expect(r, 3, f"{args[0]} --jobs 2 with an unreadable accel chunk")
    write_rec(c.p("scale.h5"), data=1e150 * rng.standard_normal((20000, 3)))
    r = c.run(["run", "scale.h5", "-o", "out_scale", "--quiet"])
    c.check(len(r.stderr_lines) <= 1, "run on 1e150-scaled noise: stderr", "at most one line",
            f"{len(r.stderr_lines)} lines: {r.stderr[:300]!r}")
    bad = rng.standard_normal((20000, 3))
    bad[100, 1] = np.nan
    write_rec(c.p("nl_units.h5"), data=bad, units="rad/s\nFAKE second line")
    c.expect(c.run(["analyze", "nl_units.h5", "-o", "b.json", "--quiet"]), 3, "analyze: NaN sample, units with \\n")
    write_csv(c.p("log.csv"), n=2000)
    r = c.run(["import", "log.csv", "--units", "furlong/fortnight\nFAKE second line", "-o", "l.h5", "--quiet"])
    c.expect(r, {0, 2, 3}, "import --units with \\n")
    # export names a channel's unknown units in its error line
    with open(c.p("nl.yaml"), "w") as f:
        f.write(MODEL_YAML.format(rate=100, white="0.01", tau="100", tau_key="tau_c_s")
                .replace("units: rad/s", 'units: "furlong/fortnight\\nFAKE second line"'))
    c.expect(c.run(["export", "nl.yaml", "--format", "px4", "--quiet"]), 3, "export, unknown units with \\n")
    write_rec(c.p("nl_units2.h5"), units="furlong/fortnight\nFAKE second line")
    c.expect(c.run(["run", "nl_units2.h5", "-o", "out_nl", "--quiet"]), {0, 3}, "run, unknown units with \\n")
    c.expect_no_temporaries()


def case_messages(c):
    data = 0.01 * np.random.default_rng(3).standard_normal((20000, 3))
    for label, t in (("increasing", np.arange(20000) / 100.0), ("constant", np.zeros(20000)),
                     ("decreasing", np.arange(20000)[::-1] / 100.0)):
        name = f"time_{label}.h5"
        write_rec(c.p(name), data=data, rate=None)
        with h5py.File(c.p(name), "r+") as f:
            f.create_dataset("time", data=t).attrs["units"] = "s"
        r = c.run(["info", name, "--quiet"])
        if label == "increasing":
            c.require_ok(r, "control: info on a recording with an increasing /time")
            continue
        c.expect(r, 3, f"info, {label} /time")
        c.expect_message(r, r"increas|monoton", "the line says the time is not increasing")
        c.expect_no_message(r, r"no time dataset", "not 'no time dataset'")
    write_rec(c.p("scale_str.h5"), data=(data * 1000).astype(np.int16), ds_attrs={"scale_factor": "0.001"})
    r = c.run(["info", "scale_str.h5", "--quiet"])
    c.expect(r, 3, "info, string scale_factor")
    c.expect_message(r, r"scale_factor.*(numer|number|string|text)|(numer|number|string|text).*scale_factor",
                     "the line says scale_factor is not numeric")
    write_rec(c.p("wide.h5"), data=np.random.default_rng(4).standard_normal((17, 20000)), axes=None)
    r = c.run(["info", "wide.h5", "--quiet"])
    c.expect(r, 3, "info, a (17, 20000) dataset")
    c.expect_message(r, r"17\s*[,x×]\s*20000|shape", "the line gives the shape")
    c.expect_no_message(r, r"20000 axes", "not '20000 axes'")
    c.simulate("rec.h5")
    write_csv(c.p("log.csv"), n=2000)
    for args in (["run", "rec.h5", "-o", ""], ["analyze", "rec.h5", "-o", ""],
                 ["simulate", "--preset", "table1", "--duration", 2000, "-o", ""],
                 ["import", "log.csv", "--units", "rad/s", "-o", ""]):
        r = c.run(args + ["--quiet"], timeout=2)
        c.expect(r, 2, f"{args[0]} -o ''")
    for args in (["analyze", "rec.h5", "--skip-start", "1e300", "-o", "s.json"],
                 ["analyze", "rec.h5", "--exclude", "0:1e300", "-o", "e.json"],
                 ["analyze", "rec.h5", "--psd-segment", "1e300", "-o", "p.json"],
                 ["simulate", "--preset", "table1", "--duration", "1e300", "-o", "d.h5"],
                 ["simulate", "--preset", "table1", "--duration", 10, "--rate", "1e300", "-o", "r.h5"],
                 ["info", "rec.h5", "--rate", "1e300"]):
        r = c.run(args + ["--quiet"], timeout=10)
        long_numbers = re.findall(r"\d{21,}", r.stderr)
        c.check(not long_numbers, f"[{c.cmd(r)}] numbers", "no number of more than 20 digits",
                f"{long_numbers[0][:40]}... in {r.stderr[:200]!r}" if long_numbers else "")
    c.expect_no_temporaries()


def case_import_default_units(c):
    write_csv(c.p("log.csv"), n=20000)
    r = c.run(["import", "log.csv", "-o", "log.h5", "--quiet"])
    c.expect_ok(r, "import without --units")
    if os.path.exists(c.p("log.h5")):
        c.expect_ok(c.run(["info", "log.h5", "--quiet"]), "info on the import")
        c.expect_ok(c.run(["analyze", "log.h5", "-o", "a.json", "--quiet"]), "analyze on the import")
        c.expect_ok(c.run(["run", "log.h5", "-o", "out", "--quiet"]), "run on the import")
    c.expect_no_temporaries()


def case_names_with_newlines(c):
    try:
        import yaml
    except ImportError:
        yaml = None
    write_rec(c.p("names.h5"), name="imu#1: gyro\nrate", axes="x\nroll,y # pitch,z: yaw")
    r = c.run(["run", "names.h5", "-o", "out", "--quiet"])
    c.expect_ok(r, "run on names with newline, '#' and ': '")
    files = [p for p, n, d in c.walk(c.p("out")) if not d and n.endswith((".yaml", ".yml"))] \
        if os.path.isdir(c.p("out")) else []
    c.check(files, "YAML outputs", "at least one YAML file in out/", files)
    if yaml is not None and os.path.exists(c.p("out", "params.yaml")):
        try:
            keys = list((yaml.safe_load(open(c.p("out", "params.yaml"))) or {}).get("channels", {}))
            c.check(any(k.startswith("imu#1: gyro\nrate/") for k in keys), "params.yaml channel names",
                    "the dataset name 'imu#1: gyro\\nrate' kept intact in the channel names", keys[:3])
        except (yaml.YAMLError, AttributeError):
            pass  # reported below
    for p in files:
        rel = os.path.relpath(p, c.w)
        if yaml is not None:
            try:
                yaml.safe_load(open(p))
            except yaml.YAMLError as e:
                c.check(False, f"{rel} parses", "valid YAML", str(e).replace("\n", " ")[:200])
        elif p.endswith("params.yaml"):
            c.expect_ok(c.run(["export", rel, "--format", "json", "--quiet"]), f"export reads {rel} back")
    if os.path.exists(c.p("out", "results.json")):
        try:
            json.load(open(c.p("out", "results.json")))
        except ValueError as e:
            c.check(False, "results.json parses", "valid JSON", str(e)[:200])
    c.expect_no_temporaries()


def case_accepted_but_wrong(c):
    write_csv(c.p("bom.csv"), n=2000, bom=True)
    r = c.run(["import", "bom.csv", "--units", "rad/s", "-o", "bom.h5", "--quiet"])
    c.expect_ok(r, "import of a CSV with a UTF-8 BOM")
    if os.path.exists(c.p("bom.h5")):
        with h5py.File(c.p("bom.h5"), "r") as f:
            shapes = {n: (f[n].shape, f[n].attrs.get("axes")) for n in f if isinstance(f[n], h5py.Dataset)}
        data_sets = [s for n, s in shapes.items() if n != "time"]
        c.check("time" in shapes and all(s[0][-1] == 3 and "time" not in str(s[1]) for s in data_sets),
                "BOM: time column", "a /time dataset and 3 data columns x,y,z", shapes)
    for word in ("nan", "inf"):
        lines = open(c.p("bom.csv"), encoding="utf-8-sig").read().split("\n")
        cells = lines[50].split(",")
        cells[2] = word
        lines[50] = ",".join(cells)
        open(c.p(f"{word}.csv"), "w").write("\n".join(lines))
        c.expect(c.run(["import", f"{word}.csv", "--units", "rad/s", "-o", f"{word}.h5", "--quiet"]), 3,
                 f"import with '{word}' in the data")
    c.expect(c.run(["import", "bom.csv", "--rate", "nan", "--units", "rad/s", "-o", "rn.h5", "--quiet"]), 2,
             "import --rate nan")
    write_rec(c.p("rec.h5"))
    c.expect(c.run(["run", "rec.h5", "--max-memory", "nan", "-o", "out", "--quiet"]), 2, "run --max-memory nan")
    model_yaml(c.p("good.yaml"))
    c.require_ok(c.run(["export", "good.yaml", "--format", "json", "-o", "good.json", "--quiet"]),
                 "control: export of a hand-written params file")
    model_yaml(c.p("dup.yaml"), extra="    white: {density: 0.02}\n")
    c.expect(c.run(["export", "dup.yaml", "--format", "json", "--quiet"]), 3, "export, duplicate key")
    model_yaml(c.p("typo.yaml"), tau_key="tua_c_s")
    c.expect(c.run(["export", "typo.yaml", "--format", "json", "--quiet"]), 3, "export, misspelled tua_c_s")
    model_yaml(c.p("zero.yaml"), white="0")
    c.expect(c.run(["export", "zero.yaml", "--format", "kalibr", "--quiet"]), 3, "export, white density 0")
    with open(c.p("field.csv"), "w") as f:
        f.write("time,x,y,z\n0,1,2,3\n0.01," + "7" * MB + "x,2,3\n0.02,1,2,3\n")
    r = c.run(["import", "field.csv", "--units", "rad/s", "-o", "field.h5", "--quiet"])
    c.expect(r, 3, "import with a 1 MB field")
    c.check(len(r.stderr.encode()) < 500, "1 MB field: error line", "< 500 bytes", f"{len(r.stderr.encode())} bytes")
    write_rec(c.p("ana.h5"), n=100000)
    c.require_ok(c.run(["analyze", "ana.h5", "-o", "a.json", "--quiet"]), "analyze ana.h5")
    a = json.load(open(c.p("a.json")))
    for ch in a["channels"]:
        ch["allan"]["tau_s"] = ch["allan"]["tau_s"][::-1]
    json.dump(a, open(c.p("rev.json"), "w"))
    c.expect(c.run(["fit", "rev.json", "-o", "rev.yaml", "--quiet"]), 3, "fit, analysis.json with reversed tau_s")
    c.expect_no_temporaries()


def case_libhdf5_crash(c):
    """A foreign file whose unchecksummed metadata makes libhdf5 itself crash
    (tests/fuzz/upstream): an input error naming the file, not a crash."""
    upstream = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fuzz", "upstream", "recording_reader")
    for name in ["h5hg-read-segv-6eb2be00", "libhdf5-f123d084"]:
        shutil.copy(os.path.join(upstream, name), c.p("damaged.h5"))
        for args in (["info", "damaged.h5"], ["analyze", "damaged.h5", "-o", "a.json"]):
            r = c.run(args, timeout=20)
            c.expect(r, 3, f"{args[0]} {name}")
            c.check("damaged.h5" in r.stderr, f"{args[0]} {name}: message", "the file named", r.stderr[:200])
        c.check(not os.path.exists(c.p("a.json")), "no output", "no a.json", "a.json exists")
    c.expect_no_temporaries()


def case_campaign_findings(c):
    """What the probing campaign (campaign.py) found after the 23 items were fixed."""
    # Non-UTF-8 text attributes: an input error, not an internal error of the JSON writer.
    write_rec(c.p("utf8.h5"), axes=np.bytes_(b"\xc0,y,z"))
    for args in (["info", "utf8.h5"], ["analyze", "utf8.h5", "-o", "a.json"]):
        c.expect(c.run(args, timeout=30), 3, f"{args[0]} with a non-UTF-8 axes attribute")
    # An array where one sample rate belongs is refused, not read as its first element.
    write_rec(c.p("array.h5"), rate=np.array([100.0, 5.0]))
    r = c.run(["info", "array.h5"], timeout=30)
    c.expect(r, 3, "info with sample_rate_hz = [100, 5]")
    c.check("single number" in r.stderr, "array rate message", "says it is not a single number", r.stderr[:200])
    # A raw non-UTF-8 byte of a YAML file never reaches stderr unescaped.
    with open(c.p("p.yaml"), "wb") as f:
        f.write(b'channels: "\\\xf4"\n')
    r = c.run(["export", "p.yaml", "--format", "json"], timeout=30)
    c.expect(r, 3, "export of a YAML with a raw 0xF4 byte")
    c.check("\ufffd" not in r.stderr and "\\xf4" in r.stderr, "escaped byte", "the byte shown as \\xf4",
            r.stderr[:200])
    c.expect_no_temporaries()


def case_long_names(c):
    name = "r" * 250 + ".h5"
    r = c.run(["simulate", "--preset", "table1", "--duration", 500, "-o", name, "--quiet"])
    c.expect_ok(r, "simulate -o <250 chars>.h5 (253 bytes)")
    c.check(os.path.exists(c.p(name)), "long output name", "the file exists", "missing")
    out = "a" * 245 + ".json"
    src = name if os.path.exists(c.p(name)) else None
    if src is None:
        c.simulate("rec.h5", duration=500)
        src = "rec.h5"
    c.expect_ok(c.run(["analyze", src, "-o", out, "--quiet"]), "analyze -o <250-byte name>")
    c.check(os.path.exists(c.p(out)), "long analysis name", "the file exists", "missing")
    c.expect_no_temporaries()


CASES = {name[len("case_"):]: fn for name, fn in sorted(globals().items()) if name.startswith("case_")}
BUDGET = {"signals": 110, "concurrent_outputs": 110, "corrupted_metadata_cost": 110, "worker_bad_alloc": 110}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", help="case name (--list shows them)")
    ap.add_argument("--exe", help="the sensornoise executable")
    ap.add_argument("--workdir", help="folder for the case's fresh temporary folder (default: the system temp)")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder even when the case passes")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--verbose", action="store_true", help="print every command with its outcome")
    a = ap.parse_args()
    global VERBOSE
    VERBOSE = a.verbose
    if a.list:
        print("\n".join(CASES))
        return 0
    if a.case not in CASES or not a.exe:
        ap.error(f"--case must be one of {', '.join(CASES)} and --exe is required")
    exe = os.path.abspath(a.exe)
    if not os.access(exe, os.X_OK):
        print(f"FAIL: {exe} is not an executable")
        return 1
    if a.workdir:
        os.makedirs(a.workdir, exist_ok=True)
    if a.workdir:  # folders kept by earlier failed runs of this case
        for old in os.listdir(a.workdir):
            if old.startswith(f"hostile-{a.case}-"):
                shutil.rmtree(os.path.join(a.workdir, old), ignore_errors=True)
    root = tempfile.mkdtemp(prefix=f"hostile-{a.case}-", dir=a.workdir)
    c = Case(a.case, exe, root, BUDGET.get(a.case, 58))
    print(f"case {a.case}: {CASES[a.case].__doc__ or ''}".strip() + f"\n  folder {c.w}", flush=True)
    t0 = time.monotonic()
    try:
        CASES[a.case](c)
    except CaseAbort as e:
        c.failures.append(str(e))
        print(f"  ABORT {e}")
    elapsed = time.monotonic() - t0
    if c.failures:
        for p, n, isdir in list(c.walk(root)):  # keep the evidence, not the bulk
            if not isdir and not os.path.islink(p) and os.path.getsize(p) > 20 * MB:
                os.remove(p)
                c.note(f"removed the large file {os.path.relpath(p, root)} from the kept folder")
        print(f"FAIL {a.case}: {len(c.failures)} of {c.checks} checks failed in {elapsed:.1f} s (folder kept: {root})")
        return 1
    print(f"PASS {a.case}: {c.checks} checks in {elapsed:.1f} s")
    if not a.keep:
        shutil.rmtree(root, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
