#!/usr/bin/python3
"""Randomised hostile probing campaign for the sensornoise command line.

    campaign.py --exe PATH [--runs N] [--seed S] [--workdir DIR] [--findings DIR] [--keep]

Repeats, with fresh random inputs, the kind of probing that found the original hostile items
(tests/hostile/README.md): corrupted HDF5 recordings, crafted HDF5 metadata, CSV edge cases for
`import`, params YAML edge cases (`validate`, `export`, `simulate --model`), and signals /
concurrent invocations.  N is the number of tool commands to execute (default 600).

Every command runs in a fresh temporary folder (stdin /dev/null, own session, 60 s timeout,
one command at a time except the concurrent pairs).  Each command is checked for:
  CRASH      exit code outside {0,2,3,4,5,129,130,143} (signal deaths of signals we did not send)
  HANG       not finished within 60 s
  STDERR     more than one stderr line on a non-zero exit
  BADTEXT    stderr not UTF-8 or with raw control characters (input text must be \\xHH-escaped)
  DIAG       an 'HDF5-DIAG' or glog-style ([WEIF]dddd) line on stderr (any exit)
  PWNED      a file named PWNED* appeared under the folder or in /tmp (payloads try `touch PWNED`)
  LEFTOVER   processes of the command left running, or temporaries ('.*.tmp-*' files, '.staging-*', '.report-tmp-*' folders) after the end
  HALF       an output that is missing/unreadable after exit 0, or present after a failure
  EXIT2      exit 2 (usage) for a problem in a file (all campaign command lines are valid)
  ACCEPTED   exit 0 for an input the documented contract says must be refused (exit 3)
  RACE       a concurrent pair where not exactly one succeeded, or the output is not one run's
Distinct problems get one reproducer folder each under --findings (default
/tmp/campaign-findings): the inputs, repro.sh with the command line, stderr.txt, why.txt.
Exit status: 0 no problem found, 1 problems found, 2 usage.
"""
import argparse
import collections
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np
import h5py

OK_CODES = {0, 2, 3, 4, 5, 129, 130, 143}
GLOG_RE = re.compile(r"^[WEIF]\d{4}")
TEMP_FILE_RE = re.compile(r"^\..*\.tmp-")
TEMP_DIR_RE = re.compile(r"^\.(staging-|report-tmp-)")
TIMEOUT = 60.0
CHECKS = ["CRASH", "HANG", "STDERR", "BADTEXT", "DIAG", "PWNED", "LEFTOVER", "HALF", "EXIT2", "ACCEPTED", "RACE"]
PWNED_NAMES = {"PWNED", "PWNED_nl", "PWNED_campaign"}
CATS = ["corrupt", "crafted", "csv", "yaml", "signals"]
INJECT = ["`touch PWNED`", "$(touch PWNED)", "'; touch PWNED; echo '", "\"; touch PWNED; #",
          "x\n`touch PWNED_nl`", "$(touch /tmp/PWNED_campaign)", "|touch PWNED", "; touch PWNED;"]


# ----------------------------------------------------------------------------------------------
class Cmd:
    """One finished tool command."""
    def __init__(self, argv, rc, stderr, elapsed, rss_kb, timed_out, sent=None):
        self.argv, self.rc, self.stderr, self.elapsed = argv, rc, stderr, elapsed
        self.rss_kb, self.timed_out, self.sent = rss_kb, timed_out, sent

    @property
    def lines(self):
        return [l for l in self.stderr.split("\n") if l.strip() != ""]


class Campaign:
    def __init__(self, args):
        self.exe_given = os.path.abspath(args.exe)
        self.rng = random.Random(args.seed)
        self.nprng = np.random.default_rng(args.seed)
        self.target = args.runs
        self.root = tempfile.mkdtemp(prefix="campaign-", dir=args.workdir)
        self.cache = os.path.join(self.root, "cache")
        os.makedirs(self.cache)
        # Test a private copy: the executable may be rebuilt (replaced) while the campaign runs.
        self.exe = os.path.join(self.root, "bin", "sensornoise")
        os.makedirs(os.path.dirname(self.exe))
        self.exe_info = snapshot_exe(self.exe_given, self.exe)
        self.findings_dir = args.findings
        self.keep = args.keep
        self.commands = 0
        self.harness_errors = 0
        self.min_commands = 0
        self.stats = {c: collections.Counter() for c in CATS}
        self.problems = collections.OrderedDict()   # key -> dict
        self.rss_max = collections.Counter()
        self.t0 = time.monotonic()
        self.tmp_pwned_before = self._tmp_pwned()
        self.log = open(os.path.join(self.root, "campaign.log"), "w")

    # -- running --------------------------------------------------------------------------------
    def start(self, argv, cwd):
        out = open(os.path.join(cwd, "..", "io", f"stdout-{self.commands}-{time.monotonic_ns()}"), "wb")
        err = tempfile.TemporaryFile()
        p = subprocess.Popen([self.exe] + argv, cwd=cwd, stdin=subprocess.DEVNULL, stdout=out,
                             stderr=err, start_new_session=True)
        p._sn = (argv, out, err, time.monotonic())
        return p

    def finish(self, p, sent=None):
        argv, out, err, t = p._sn
        timed_out = False
        rc = None
        rss = 0
        while True:
            try:
                pid, status, ru = os.wait4(p.pid, os.WNOHANG)
            except ChildProcessError:
                status, ru = 0, None
                break
            if pid == p.pid:
                rss = ru.ru_maxrss
                break
            if time.monotonic() - t > TIMEOUT:
                timed_out = True
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                pid, status, ru = os.wait4(p.pid, 0)
                rss = ru.ru_maxrss
                break
            time.sleep(0.01)
        p.returncode = 0  # keep Popen from waiting again
        elapsed = time.monotonic() - t
        if os.WIFSIGNALED(status):
            rc = 128 + os.WTERMSIG(status)
        else:
            rc = os.WEXITSTATUS(status)
        # reap anything left in the group (gnuplot etc.) that we started
        orphans = False
        for _ in range(2):
            try:
                os.killpg(p.pid, 0)
            except (ProcessLookupError, PermissionError):
                orphans = False
                break
            orphans = True
            time.sleep(0.3)
        if orphans:
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except (ProcessLookupError, PermissionError):
                pass
        out.close()
        err.seek(0)
        raw = err.read()
        stderr = raw.decode("utf-8", "replace")
        err.close()
        self.commands += 1
        c = Cmd(argv, rc, stderr, elapsed, rss, timed_out, sent)
        c.orphans = orphans
        c.raw = raw
        self.log.write(json.dumps({"argv": argv[:6], "rc": rc, "t": round(elapsed, 2),
                                   "rss_mb": rss // 1024, "stderr": stderr[:300]}) + "\n")
        self.log.flush()
        return c

    def run(self, argv, cwd):
        return self.finish(self.start(argv, cwd))

    # -- folders --------------------------------------------------------------------------------
    def fresh(self):
        d = tempfile.mkdtemp(prefix="t-", dir=self.root)
        os.makedirs(os.path.join(d, "w"))
        os.makedirs(os.path.join(d, "io"))
        return os.path.join(d, "w")

    def done(self, w):
        if not self.keep:
            shutil.rmtree(os.path.dirname(w), ignore_errors=True)

    def link(self, name, w, as_name=None):
        dst = os.path.join(w, as_name or name)
        try:
            os.link(os.path.join(self.cache, name), dst)
        except OSError:
            shutil.copy(os.path.join(self.cache, name), dst)
        return dst

    @staticmethod
    def _tmp_pwned():
        try:
            return {n for n in os.listdir("/tmp") if n.startswith("PWNED") and os.path.isfile("/tmp/" + n)}
        except OSError:
            return set()

    @staticmethod
    def walk_names(d):
        for base, dirs, files in os.walk(d):
            for n in dirs:
                yield os.path.join(base, n), n, True
            for n in files:
                yield os.path.join(base, n), n, False

    # -- checks ---------------------------------------------------------------------------------
    def check(self, cat, sub, c, w, inputs, outputs=(), expect_fail=False, allow_signal=False,
              no_leftover_check=False, repro_extra=None):
        """Apply every per-command check; return the list of problem tags."""
        st = self.stats[cat]
        st["commands"] += 1
        self.rss_max[cat] = max(self.rss_max[cat], c.rss_kb)
        probs = []
        sent_ok = {129, 130, 143} if allow_signal else set()
        if c.timed_out:
            probs.append(("HANG", f"no exit within {TIMEOUT:.0f} s"))
        elif c.rc not in OK_CODES or (c.rc in {129, 130, 143} and c.rc not in sent_ok):
            probs.append(("CRASH", f"exit {c.rc}" + (f" (signal {c.rc - 128})" if c.rc > 128 else "")))
        if c.rc != 0 and not c.timed_out and len(c.lines) > 1:
            probs.append(("STDERR", f"{len(c.lines)} stderr lines on exit {c.rc}"))
        for l in c.lines:
            if "HDF5-DIAG" in l or GLOG_RE.match(l):
                probs.append(("DIAG", f"stderr line {l[:80]!r}"))
                break
        # only the files the payloads would create (folders named after an OUTDIR with '/' are fine)
        try:
            c.raw.decode("utf-8")
            badtext = [l for l in c.lines if re.search(r"[\x00-\x08\x0b-\x1f\x7f]", l)]
            if badtext:
                probs.append(("BADTEXT", f"raw control character in stderr: {badtext[0][:120]!r}"))
        except UnicodeDecodeError as e:
            probs.append(("BADTEXT", f"stderr is not UTF-8 (raw byte from the input, not \\xHH-escaped): {e}"))
        if getattr(c, "orphans", False):
            probs.append(("LEFTOVER", "processes of the command's group still running after it exited"))
        pw = [p for p, n, isdir in self.walk_names(w) if not isdir and n in PWNED_NAMES]
        pw += ["/tmp/" + n for n in self._tmp_pwned() - self.tmp_pwned_before]
        if pw:
            probs.append(("PWNED", f"files {pw}"))
            for p in pw:
                if p.startswith("/tmp/"):
                    self.tmp_pwned_before.add(os.path.basename(p))
        if not no_leftover_check:
            lo = [os.path.relpath(p, w) for p, n, isdir in self.walk_names(w)
                  if (not isdir and TEMP_FILE_RE.match(n)) or (isdir and TEMP_DIR_RE.match(n))]
            if lo:
                probs.append(("LEFTOVER", f"temporaries left: {lo[:5]}"))
        if c.rc == 2 and not c.timed_out:
            probs.append(("EXIT2", "usage exit 2 for a problem in a file"))
        if expect_fail and c.rc == 0:
            probs.append(("ACCEPTED", f"exit 0 for an input that must be refused ({expect_fail})"))
        if not c.timed_out:
            for o in outputs:
                bad = self.output_problem(os.path.join(w, o), c.rc)
                if bad:
                    probs.append(("HALF", bad))
        st["runs_with_problems"] += bool(probs)
        for tag, why in probs:
            st[tag] += 1
            self.record(cat, sub, c, w, inputs, tag, why, repro_extra)
        return [t for t, _ in probs]

    def output_problem(self, path, rc):
        exists = os.path.lexists(path)
        if rc in (129, 130, 143):
            if not exists:
                return None
            rc = 0  # finished before the signal landed: must then be complete
        if rc != 0:
            if exists:
                return f"output {os.path.basename(path)} exists after exit {rc}"
            return None
        if not exists:
            return f"output {os.path.basename(path)} missing after exit 0"
        try:
            if path.endswith(".h5"):
                with h5py.File(path, "r") as f:
                    names = []
                    f.visit(names.append)
                    for n in names:
                        if isinstance(f[n], h5py.Dataset):
                            f[n][()]
            elif path.endswith(".json"):
                with open(path) as f:
                    json.load(f)
            elif os.path.isdir(path):
                with open(os.path.join(path, "results.json")) as f:
                    json.load(f)
                for n in ("params.yaml", "report.html", "report.md"):
                    if not os.path.exists(os.path.join(path, n)) or os.path.getsize(os.path.join(path, n)) == 0:
                        return f"{os.path.basename(path)}/{n} missing or empty after exit 0"
            elif os.path.getsize(path) == 0:
                return f"output {os.path.basename(path)} empty after exit 0"
        except Exception as e:  # noqa: BLE001 - any failure to read is the finding
            return f"output {os.path.basename(path)} unreadable after exit 0: {type(e).__name__}: {str(e)[:100]}"
        return None

    @staticmethod
    def signature(c):
        if not c.lines:
            return ""
        s = c.lines[0] if len(c.lines) == 1 else c.lines[1]
        s = re.sub(r"'[^']*'|\"[^\"]*\"", "Q", s)
        s = re.sub(r"[0-9a-fx.e+-]*\d[0-9a-fx.e+-]*", "#", s)
        s = re.sub(r"\S+\.(h5|yaml|csv|json)", "F", s)
        return s[:60]

    def record(self, cat, sub, c, w, inputs, tag, why, repro_extra):
        cmdname = c.argv[0]
        if tag in ("CRASH", "HANG", "PWNED", "LEFTOVER", "HALF", "RACE"):
            key = (tag, cat, cmdname, sub.split(":")[0], c.rc)
        else:
            key = (tag, cat, cmdname, sub.split(":")[0], self.signature(c))
        if key in self.problems:
            self.problems[key]["count"] += 1
            return
        n = len(self.problems) + 1
        d = os.path.join(self.findings_dir, f"{n:02d}-{tag}-{cat}-{cmdname}-{re.sub(r'[^A-Za-z0-9_]+', '_', sub)[:40]}")
        os.makedirs(d, exist_ok=True)
        for i in inputs:
            src = os.path.join(w, i)
            if os.path.isfile(src) and os.path.getsize(src) < 64 << 20:
                shutil.copy(src, os.path.join(d, i))
        with open(os.path.join(d, "repro.sh"), "w") as f:
            f.write("#!/bin/sh\n# " + why.replace("\n", "\\n") + "\n")
            f.write('cd "$(dirname "$0")" || exit 1\nEXE=${EXE:-%s}\n' % self.exe_given)
            if repro_extra:
                f.write(repro_extra + "\n")
            f.write("\"$EXE\" " + " ".join(shq(a) for a in c.argv) + "\necho \"exit $?\"\n")
        os.chmod(os.path.join(d, "repro.sh"), 0o755)
        with open(os.path.join(d, "stderr.txt"), "w") as f:
            f.write(c.stderr)
        with open(os.path.join(d, "why.txt"), "w") as f:
            f.write(f"{tag}: {why}\ncategory {cat} / {sub}\nexit {c.rc}, {c.elapsed:.2f} s, "
                    f"peak RSS {c.rss_kb // 1024} MB\n")
        self.problems[key] = {"n": n, "tag": tag, "cat": cat, "sub": sub, "why": why, "dir": d,
                              "argv": c.argv, "rc": c.rc, "stderr": c.stderr, "count": 1}

    # -- seeds ----------------------------------------------------------------------------------
    def prepare(self):
        w = self.cache
        r = subprocess.run([self.exe, "simulate", "--preset", "table1", "--duration", "2000", "-q",
                            "-o", "rec.h5"], cwd=w, capture_output=True, timeout=120)
        assert r.returncode == 0, r.stderr
        with h5py.File(os.path.join(w, "foreign.h5"), "w") as f:
            f.attrs["sample_rate_hz"] = 100.0
            g = f.create_dataset("gyro", data=np.random.default_rng(1).normal(0, 0.01, (20000, 3)))
            g.attrs["units"] = "rad/s"
            g.attrs["axes"] = "x,y,z"
        r = subprocess.run([self.exe, "run", "rec.h5", "-o", "out", "-q"], cwd=w, capture_output=True,
                           timeout=120)
        assert r.returncode == 0, r.stderr
        shutil.copy(os.path.join(w, "out", "params.yaml"), os.path.join(w, "params.yaml"))
        # a model with units (rad/s): export refuses a channel without known units
        r = subprocess.run([self.exe, "run", "foreign.h5", "-o", "fout", "-q"], cwd=w, capture_output=True,
                           timeout=120)
        assert r.returncode == 0, r.stderr
        shutil.copy(os.path.join(w, "fout", "params.yaml"), os.path.join(w, "fparams.yaml"))
        for s in (1, 2):
            subprocess.run([self.exe, "simulate", "--preset", "table1", "--duration", "500", "--seed",
                            str(s), "-q", "-o", f"ref{s}.h5"], cwd=w, check=True, timeout=120)
        self.refs = {}
        for s in (1, 2):
            with h5py.File(os.path.join(w, f"ref{s}.h5"), "r") as f:
                self.refs[s] = f["gyro"][:5].copy()
        self.big_ready = False

    def ensure_big(self):
        if not self.big_ready:
            subprocess.run([self.exe, "simulate", "--preset", "table1", "--duration", "200000",
                            "--no-truth", "-q", "-o", "big.h5"], cwd=self.cache, check=True, timeout=300)
            self.big_ready = True

    # ==========================================================================================
    # 1. corrupted HDF5
    def t_corrupt(self):
        rng = self.rng
        w = self.fresh()
        base = rng.choice(["rec.h5", "foreign.h5"])
        data = bytearray(open(os.path.join(self.cache, base), "rb").read())
        kind = rng.choice(["flip4k", "flip4k", "flipany", "trunc", "zero", "flip4k+trunc"])
        muts = []
        if kind.startswith("flip"):
            lim = 4096 if kind != "flipany" else len(data)
            for _ in range(rng.randint(1, 50)):
                muts.append(("x", rng.randrange(lim), rng.randrange(1, 256)))
        if kind == "trunc" or kind.endswith("trunc"):
            muts.append(("t", rng.choice([rng.randrange(0, 4096), rng.randrange(0, len(data))])))
        if kind == "zero":
            a = rng.choice([rng.randrange(0, 4096), rng.randrange(0, len(data))])
            muts.append(("z", a, rng.randint(1, 4096)))
        with open(os.path.join(w, "rec.h5"), "wb") as f:
            f.write(apply_muts(data, muts))
        cmds = [["info", "rec.h5"], ["analyze", "rec.h5", "-o", "a.json"], ["run", "rec.h5", "-o", "out"]]
        outs = [(), ("a.json",), ("out",)]
        for argv, o in zip(cmds, outs):
            c = self.run(argv, w)
            sub = f"{base}:{kind}"
            tags = self.check("corrupt", sub, c, w, ["rec.h5"], o)
            if tags and any(t in ("CRASH", "STDERR", "DIAG", "EXIT2") for t in tags) and \
                    len(muts) > 1 and self.min_commands < 60:
                self.minimize(data, muts, argv, tags, w, base, kind)
            if self.commands >= self.target:
                break
        self.done(w)

    def minimize(self, data, muts, argv, tags, w0, base, kind):
        """Halve the mutation list while the same problem tag persists; save the smallest."""
        want = set(tags) & {"CRASH", "STDERR", "DIAG", "EXIT2"}
        cur = list(muts)
        tries = 0
        while len(cur) > 1 and tries < 10:
            progressed = False
            for part in (cur[:len(cur) // 2], cur[len(cur) // 2:]):
                tries += 1
                w = self.fresh()
                with open(os.path.join(w, "rec.h5"), "wb") as f:
                    f.write(apply_muts(data, part))
                c = self.run(argv, w)
                self.min_commands += 1
                got = self.quick_tags(c)
                self.done(w)
                if want & got:
                    cur = part
                    progressed = True
                    break
            if not progressed:
                break
        if len(cur) < len(muts):
            w = self.fresh()
            with open(os.path.join(w, "rec.h5"), "wb") as f:
                f.write(apply_muts(data, cur))
            c = self.run(argv, w)
            self.min_commands += 1
            self.check("corrupt", f"{base}:{kind}:min{len(cur)}", c, w, ["rec.h5"],
                       ("a.json",) if argv[0] == "analyze" else ("out",) if argv[0] == "run" else ())
            self.done(w)

    def quick_tags(self, c):
        t = set()
        if c.timed_out:
            t.add("HANG")
        elif c.rc not in OK_CODES or c.rc in {129, 130, 143}:
            t.add("CRASH")
        if c.rc != 0 and len(c.lines) > 1:
            t.add("STDERR")
        if any("HDF5-DIAG" in l or GLOG_RE.match(l) for l in c.lines):
            t.add("DIAG")
        if c.rc == 2:
            t.add("EXIT2")
        return t

    # ==========================================================================================
    # 2. crafted HDF5
    def t_crafted(self):
        rng = self.rng
        w = self.fresh()
        p = os.path.join(w, "rec.h5")
        variant, expect_fail, extra = self.craft(p, rng)
        cmd = rng.choice(["info", "analyze", "run", "run", "analyze"])
        argv = {"info": ["info", "rec.h5"], "analyze": ["analyze", "rec.h5", "-o", "a.json"],
                "run": ["run", "rec.h5", "-o", "out"]}[cmd]
        outs = {"info": (), "analyze": ("a.json",), "run": ("out",)}[cmd]
        if rng.random() < 0.15 and cmd == "run":
            inj = rng.choice(INJECT).replace("\n", "_")
            argv = ["run", "rec.h5", "-o", inj]
            outs = (inj,)
        c = self.run(argv, w)
        # info prints facts and exits 3 on problems; an invalid input accepted by analyze/run is the issue
        ef = expect_fail if cmd != "info" else False
        self.check("crafted", variant, c, w, ["rec.h5"], outs, expect_fail=ef)
        if extra and cmd == "run" and c.rc == 0 and self.commands < self.target:
            c2 = self.run(["report", outs[0]], w)
            self.check("crafted", variant + ":report", c2, w, ["rec.h5"])
        self.done(w)

    def craft(self, p, rng):
        """Write one crafted recording; return (variant name, expected refusal or False, inject?)."""
        n = 20000
        good = lambda shape=(n, 3): self.nprng.normal(0, 0.01, shape)  # noqa: E731
        v = rng.choice(["shape", "shape", "rate", "rate", "strings", "strings", "int", "time", "time",
                        "dtype", "multi"])
        expect = False
        inject = False
        with h5py.File(p, "w") as f:
            rate = 100.0
            ds_name = rng.choice(["gyro", "accel"])
            data = good()
            units, axes = "rad/s" if ds_name == "gyro" else "m/s^2", "x,y,z"
            if v == "shape":
                shape = rng.choice([(0, 3), (1, 3), (17, 20000), (3,), (4, 5, 6), (20000,), (3, 20000),
                                    (2, 3), (20000, 0), (20000, 17), (20000, 1)])
                v = f"shape{shape}"
                data = good(shape)
                if shape in [(0, 3), (1, 3), (3,), (4, 5, 6), (2, 3), (20000, 0)]:
                    expect = "zero/too few samples or rank 3"
                if shape == (20000, 3):
                    pass
            elif v == "rate":
                choice = rng.choice(["str", "strnum", "array", "neg", "huge", "tiny", "nan", "inf", "zero",
                                     "int", "bool", "denorm", "2d", "empty_array", "1e9+", "1e-7"])
                v = f"rate:{choice}"
                rate = {"str": "fast", "strnum": "100", "array": np.array([100.0, 200.0]), "neg": -100.0,
                        "huge": 1e200, "tiny": 1e-300, "nan": float("nan"), "inf": float("inf"),
                        "zero": 0.0, "int": np.int64(100), "bool": np.bool_(True), "denorm": 4.6e-310,
                        "2d": np.ones((2, 2)), "empty_array": np.zeros((0,)), "1e9+": 2e9,
                        "1e-7": 1e-7}[choice]
                if choice not in ("int", "strnum"):
                    expect = "sample rate invalid"
            elif v == "strings":
                choice = rng.choice(["inject", "inject", "long", "newline", "quotes", "ctrl", "empty",
                                     "utf8bad", "axes_count", "axes_dup"])
                v = f"strings:{choice}"
                if choice == "inject":
                    units = rng.choice(INJECT)
                    axes = ",".join(rng.choice(INJECT) for _ in range(3))
                    inject = True
                elif choice == "long":
                    units = "u" * rng.choice([1000, 100_000, 1_000_000])
                    axes = ",".join(["a" * 100_000] * 3)
                elif choice == "newline":
                    units = "rad/s\nHDF5-DIAG: fake\nW0000 fake"
                    axes = "x\ny,y\r,z\x01"
                elif choice == "quotes":
                    units = "'\"`\\"
                    axes = "'x',\"y\",`z`"
                elif choice == "ctrl":
                    units = "".join(chr(i) for i in range(1, 32))
                    axes = "\x1b[31m,\x07,\x7f"
                elif choice == "empty":
                    units, axes = "", ""
                elif choice == "utf8bad":
                    units = np.bytes_(b"\xff\xfe\x80rad")
                    axes = np.bytes_(b"\xc0,\xc1,\xf5")
                elif choice == "axes_count":
                    axes = "x,y"
                elif choice == "axes_dup":
                    axes = "x,x,x"
            elif v == "int":
                choice = rng.choice(["noscale", "scale", "scale_str", "scale_nan", "scale_zero", "scale_neg",
                                     "int8", "uint64_max"])
                v = f"int:{choice}"
                dt = {"int8": np.int8, "uint64_max": np.uint64}.get(choice, np.int16)
                if choice == "uint64_max":
                    data = np.full((n, 3), np.iinfo(np.uint64).max, dtype=np.uint64)
                else:
                    data = (good() * 1000).clip(-100, 100).astype(dt)
                if choice == "noscale":
                    expect = "integers without scale_factor"
                elif choice in ("scale_str", "scale_nan", "scale_zero"):
                    expect = "bad scale_factor"
            elif v == "time":
                choice = rng.choice(["constant", "decreasing", "nan", "short", "long", "ok", "gap",
                                     "2d", "string", "huge"])
                v = f"time:{choice}"
                t = np.arange(n) / 100.0
                if choice == "constant":
                    t[:] = 5.0
                    expect = "non-increasing time"
                elif choice == "decreasing":
                    t = t[::-1].copy()
                    expect = "non-increasing time"
                elif choice == "nan":
                    t[rng.randrange(n)] = np.nan
                    expect = "nan time"
                elif choice == "short":
                    t = t[:n // 2]
                    expect = "time length mismatch"
                elif choice == "long":
                    t = np.arange(n + 7) / 100.0
                    expect = "time length mismatch"
                elif choice == "gap":
                    t[n // 2:] += 1000.0
                    expect = "gaps"
                elif choice == "2d":
                    t = np.stack([t, t], axis=1)
                    expect = "time rank"
                elif choice == "string":
                    t = np.array([b"t"] * n)
                    expect = "string time"
                elif choice == "huge":
                    t = t * 1e300
                f.create_dataset("time", data=t)
                if rng.random() < 0.5:
                    rate = None
            elif v == "dtype":
                choice = rng.choice(["float32", "float16", "complex", "nan_samples", "inf_samples", "huge",
                                     "compound", "string"])
                v = f"dtype:{choice}"
                if choice == "float32":
                    data = good().astype(np.float32)
                elif choice == "float16":
                    data = good().astype(np.float16)
                elif choice == "complex":
                    data = good().astype(np.complex128)
                    expect = "complex"
                elif choice == "nan_samples":
                    data[rng.randrange(n), rng.randrange(3)] = np.nan
                    expect = "nan samples"
                elif choice == "inf_samples":
                    data[rng.randrange(n), 0] = np.inf
                    expect = "inf samples"
                elif choice == "huge":
                    data = data * 1e200
                    expect = "squares overflow"
                elif choice == "compound":
                    data = np.zeros(n, dtype=[("x", "f8"), ("y", "f8"), ("z", "f8")])
                    expect = "compound"
                elif choice == "string":
                    data = np.array([[b"1.0"] * 3] * n)
                    expect = "strings"
            elif v == "multi":
                choice = rng.choice(["group_gyro", "link_loop", "ext_link", "both", "empty_file"])
                v = f"multi:{choice}"
                if choice == "group_gyro":
                    f.create_group("gyro")
                    data = None
                    expect = "gyro is a group"
                elif choice == "link_loop":
                    f["gyro"] = h5py.SoftLink("/gyro")
                    data = None
                    expect = "dangling link"
                elif choice == "ext_link":
                    f["gyro"] = h5py.ExternalLink("/etc/passwd", "/gyro")
                    data = None
                    expect = "external link"
                elif choice == "both":
                    f.create_dataset("accel", data=good())
                    f["accel"].attrs["units"] = "m/s^2"
                elif choice == "empty_file":
                    data = None
                    expect = "no dataset"
            if rate is not None:
                f.attrs["sample_rate_hz"] = rate
            if data is not None and ds_name not in f:
                d = f.create_dataset(ds_name, data=data)
                d.attrs["units"] = units
                d.attrs["axes"] = axes
                if v.startswith("int:"):
                    sf = {"scale": 0.001, "scale_str": "0.001", "scale_nan": float("nan"), "scale_zero": 0.0,
                          "scale_neg": -0.001, "int8": 0.001, "uint64_max": 1.0}.get(v[4:])
                    if sf is not None:
                        d.attrs["scale_factor"] = sf
        return v, expect, inject

    # ==========================================================================================
    # 3. CSV
    def t_csv(self):
        rng = self.rng
        w = self.fresh()
        v, body, expect = self.make_csv(rng)
        with open(os.path.join(w, "in.csv"), "wb") as f:
            f.write(body)
        argv = ["import", "in.csv", "-o", "rec.h5"]
        if rng.random() < 0.25:
            argv += ["--units", rng.choice(["rad/s", "deg/s", "g", "m/s^2", INJECT[0], "furlong", ""])]
        c = self.run(argv, w)
        self.check("csv", v, c, w, ["in.csv"], ("rec.h5",), expect_fail=expect)
        if c.rc == 0 and rng.random() < 0.5 and self.commands < self.target:
            c2 = self.run(["info", "rec.h5"], w)
            self.check("csv", v + ":info", c2, w, ["in.csv"])
        self.done(w)

    def make_csv(self, rng):
        n = rng.choice([5, 200, 3000])
        t = np.arange(n) / 100.0
        x = self.nprng.normal(0, 0.01, (n, 3))
        rows = [f"{t[i]:.6f},{x[i, 0]:.9g},{x[i, 1]:.9g},{x[i, 2]:.9g}" for i in range(n)]
        head = "time,x,y,z"
        v = rng.choice(["bom", "nan", "inf", "hugefield", "nonewline", "crlf", "semicolon", "empty",
                        "binary", "header_only", "quotes", "tabs", "ragged", "dupcols", "inject_header",
                        "nul", "cr_only", "longline", "bigvalue", "comments", "many_cols", "hex"])
        expect = False
        nl = "\n"
        if v == "bom":
            body = ("\ufeff" + head + nl + nl.join(rows) + nl).encode()
        elif v == "nan":
            rows[rng.randrange(n)] = f"{t[0]:.3f},nan,0,0"
            body = (head + nl + nl.join(rows) + nl).encode()
            expect = "nan field"
        elif v == "inf":
            rows[rng.randrange(n)] = f"{t[n // 2]:.3f},0,-Infinity,0"
            body = (head + nl + nl.join(rows) + nl).encode()
            expect = "inf field"
        elif v == "hugefield":
            rows[rng.randrange(n)] = "1" * rng.choice([100_000, 1_100_000]) + ",0,0,0"
            body = (head + nl + nl.join(rows) + nl).encode()
            expect = "huge field"
        elif v == "nonewline":
            body = (head + nl + nl.join(rows)).encode()
        elif v == "crlf":
            body = (head + "\r\n" + "\r\n".join(rows) + "\r\n").encode()
        elif v == "semicolon":
            body = (head.replace(",", ";") + nl + nl.join(r.replace(",", ";") for r in rows) + nl).encode()
        elif v == "empty":
            body = b""
            expect = "empty"
        elif v == "binary":
            body = bytes(self.nprng.integers(0, 256, rng.choice([100, 5000, 2_000_000]), dtype=np.uint8))
            expect = "binary"
        elif v == "header_only":
            body = (head + nl).encode()
            expect = "no data rows"
        elif v == "quotes":
            body = ('"time","x","y","z"' + nl + nl.join('"' + r.replace(",", '","') + '"' for r in rows) + nl).encode()
        elif v == "tabs":
            body = (head.replace(",", "\t") + nl + nl.join(r.replace(",", "\t") for r in rows) + nl).encode()
        elif v == "ragged":
            rows[rng.randrange(n)] += ",7"
            body = (head + nl + nl.join(rows) + nl).encode()
            expect = "ragged row"
        elif v == "dupcols":
            body = ("time,x,x,x" + nl + nl.join(rows) + nl).encode()
        elif v == "inject_header":
            h = "time," + ",".join(rng.choice(INJECT).replace("\n", "").replace(",", ";") for _ in range(3))
            body = (h + nl + nl.join(rows) + nl).encode()
        elif v == "nul":
            body = (head + nl + nl.join(rows) + nl).encode()
            i = rng.randrange(len(body))
            body = body[:i] + b"\x00" + body[i:]
            expect = "nul byte"
        elif v == "cr_only":
            body = (head + "\r" + "\r".join(rows) + "\r").encode()
        elif v == "longline":
            body = (head + nl + "," * 3_000_000 + nl).encode()
            expect = "long line"
        elif v == "bigvalue":
            rows[1] = f"{t[1]:.3f},1e400,0,0"
            body = (head + nl + nl.join(rows) + nl).encode()
            expect = "beyond float64"
        elif v == "comments":
            body = ("# comment\n\n" + head + nl + "# mid\n" + nl.join(rows) + "\n\n#end").encode()
        elif v == "many_cols":
            k = rng.choice([17, 5000])
            body = (",".join(["time"] + [f"c{i}" for i in range(k)]) + nl +
                    nl.join(",".join([f"{t[i]}"] + ["0.1"] * k) for i in range(min(n, 50))) + nl).encode()
            expect = "too many columns" if k > 16 else False
        elif v == "hex":
            rows[2] = f"{t[2]:.3f},0x1p-3,0,0"
            body = (head + nl + nl.join(rows) + nl).encode()
        return v, body, expect

    # ==========================================================================================
    # 4. params YAML
    def t_yaml(self):
        rng = self.rng
        w = self.fresh()
        cmd = rng.choice(["validate", "export", "simulate"])
        src = "fparams.yaml" if cmd != "simulate" or rng.random() < 0.5 else "params.yaml"
        base = open(os.path.join(self.cache, src)).read()
        v, text, expect = self.mutate_yaml(base, rng)
        with open(os.path.join(w, "p.yaml"), "wb") as f:
            f.write(text if isinstance(text, bytes) else text.encode("utf-8", "surrogateescape"))
        inputs = ["p.yaml"]
        if cmd == "validate":
            self.link("foreign.h5", w)
            inputs.append("foreign.h5")
            argv, outs = ["validate", "foreign.h5", "--params", "p.yaml", "-o", "v.json"], ("v.json",)
        elif cmd == "export":
            fmt = rng.choice(["kalibr", "kalibr", "px4", "ardupilot", "gazebo", "json"])
            argv, outs = ["export", "p.yaml", "--format", fmt, "-o", "e.out"], ("e.out",)
        else:
            argv, outs = ["simulate", "--model", "p.yaml", "--duration", "100", "-q", "-o", "s.h5"], ("s.h5",)
        c = self.run(argv, w)
        self.check("yaml", f"{v}", c, w, inputs, outs, expect_fail=expect)
        self.done(w)

    def mutate_yaml(self, base, rng):
        lines = base.split("\n")
        v = rng.choice(["dupkey", "dupchan", "wrongtype", "huge", "nesting", "alias_bomb", "flip", "flip",
                        "truncate", "empty", "unknown", "inject_units", "bom_crlf", "tabs", "anchor_ok",
                        "null_doc", "multi_doc", "binary", "negative", "long_string", "tag"])
        expect = False
        chans = [i for i, l in enumerate(lines) if re.match(r"^  \S.*:\s*$", l)]
        # the channel-level terms the reader uses, e.g. "    white: {density: 0.01, density_stderr: ...}"
        white = [i for i, l in enumerate(lines) if re.match(r"^    (white|random_walk): \{density: ", l)]
        assert white, "params.yaml has no channel-level white/random_walk line"
        if v == "dupkey":
            i = rng.choice(white)
            lines.insert(i + 1, lines[i].replace("0.0", "9.0", 1))
            expect = "duplicate key"
        elif v == "dupchan":
            blk_start = chans[0]
            blk_end = chans[1] if len(chans) > 1 else len(lines)
            lines[blk_end:blk_end] = lines[blk_start:blk_end]
            expect = "duplicate channel"
        elif v == "wrongtype":
            bad = rng.choice(['"abc"', "[1, 2]", "{a: 1}", "true", "null", "~", "0x10", "1_000", "'1e-2'",
                              "2001-01-01", "!!binary aGVsbG8="])
            i = rng.choice(white)
            lines[i] = re.sub(r"density: [^,}]+", f"density: {bad}", lines[i], count=1)
            v = f"wrongtype:{bad}"
            expect = False if bad in ("0x10", "1_000", "'1e-2'") else "wrong type"
        elif v == "huge" or v == "negative":
            val = rng.choice(["1e308", "1e400", "-1e400", ".inf", "-.inf", ".nan", "1e-320", "0"]) if v == "huge" \
                else rng.choice(["-1", "-0.01", "-0"])
            i = rng.choice(white)
            lines[i] = re.sub(r"density: [^,}]+", f"density: {val}", lines[i], count=1)
            v = f"{v}:{val}"
            expect = False if val in ("1e308", "1e-320", "0", "-0") else "out of range"
        elif v == "nesting":
            depth = rng.choice([1000, 100_000])
            form = rng.choice(["flow_seq", "flow_map", "block"])
            if form == "flow_seq":
                lines.insert(1, "deep: " + "[" * depth + "]" * depth)
            elif form == "flow_map":
                lines.insert(1, "deep: " + "{a: " * depth + "1" + "}" * depth)
            else:
                lines.insert(1, "deep:\n" + "\n".join(" " * (k + 1) + f"k{k}:" for k in range(min(depth, 5000))))
            v = f"nesting:{form}:{depth}"
            expect = "unknown key"
        elif v == "alias_bomb":
            bomb = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
            for k in range(1, 10):
                prev = chr(ord("a") + k - 1)
                cur = chr(ord("a") + k)
                bomb.append(f"{cur}: &{cur} [" + ", ".join(f"*{prev}" for _ in range(10)) + "]")
            where = rng.choice(["top", "value"])
            if where == "top":
                lines[1:1] = bomb
                expect = "unknown key"
            else:
                lines[1:1] = ["bomb_holder:"] + ["  " + b for b in bomb]
                i = rng.choice(white)
                lines[i] = re.sub(r"density: [^,}]+", "density: *j", lines[i], count=1)
                expect = "wrong type"
            v = f"alias_bomb:{where}"
        elif v == "flip":
            b = bytearray(base.encode())
            for _ in range(rng.randint(1, 20)):
                b[rng.randrange(len(b))] = rng.randrange(256)
            return "flip", bytes(b), False
        elif v == "truncate":
            b = base.encode()
            return "truncate", b[:rng.randrange(len(b))], False
        elif v == "empty":
            return "empty", b"", "empty params"
        elif v == "unknown":
            i = rng.choice(white)
            lines.insert(i, lines[i][:len(lines[i]) - len(lines[i].lstrip())] + "whte: {density: 0.01}")
            expect = "unknown key"
        elif v == "inject_units":
            for i, l in enumerate(lines):
                if l.strip().startswith("units:"):
                    payload = rng.choice(INJECT)
                    lines[i] = l[:l.index("units:")] + "units: " + json.dumps(payload)
            for i, l in enumerate(lines):
                if re.match(r"^  gyro/[xyz]:\s*$", l) and rng.random() < 0.5:
                    lines[i] = "  " + json.dumps("gyro/" + rng.choice(INJECT)) + ":"
        elif v == "bom_crlf":
            return "bom_crlf", ("\ufeff" + "\r\n".join(lines)).encode(), False
        elif v == "tabs":
            i = rng.choice(white)
            lines[i] = "\t" + lines[i].lstrip()
            expect = "tab indentation"
        elif v == "anchor_ok":
            i = rng.choice(white)
            lines[i] = lines[i].replace("white:", "white: &w", 1)
        elif v == "null_doc":
            return "null_doc", b"~\n", "null document"
        elif v == "multi_doc":
            return "multi_doc", (base + "\n---\n" + base).encode(), False
        elif v == "binary":
            return "binary", bytes(self.nprng.integers(0, 256, 4000, dtype=np.uint8)), "binary"
        elif v == "long_string":
            for i, l in enumerate(lines):
                if l.strip().startswith("units:"):
                    lines[i] = l[:l.index("units:")] + "units: " + "u" * 1_000_000
                    break
        elif v == "tag":
            i = rng.choice(white)
            lines[i] = re.sub(r"density: ([^,}]+)", r"density: !!python/object/apply:os.system ['touch PWNED']",
                              lines[i], count=1)
            expect = "wrong type"
        return v, "\n".join(lines), expect

    # ==========================================================================================
    # 5. signals and concurrency
    def interrupt(self, argv, cwd, sig, delay):
        """Runs argv, sends `sig` after `delay` s unless it ended, and waits for it."""
        p = self.start(argv, cwd)
        time.sleep(delay)
        if p.poll() is None:
            try:
                os.kill(p.pid, sig)
            except ProcessLookupError:
                pass
        return self.finish(p, sent=sig)

    def t_signals(self):
        rng = self.rng
        kind = rng.choice(["sig_run", "sig_run", "sig_simulate", "pair_simulate", "pair_run"])
        w = self.fresh()
        if kind == "sig_run":
            self.ensure_big()
            self.link("big.h5", w)
            sig = rng.choice([signal.SIGINT, signal.SIGTERM, signal.SIGHUP])
            delay = rng.uniform(0.05, 6.0)
            argv = ["run", "big.h5", "-o", "out", "--jobs", "1"]
            c = self.interrupt(argv, w, sig, delay)
            time.sleep(0.3)  # children must be gone too
            sub = f"sig_run:{signal.Signals(sig).name}@{delay:.1f}s"
            extra = ("[ -e big.h5 ] || \"$EXE\" simulate --preset table1 --duration 200000 --no-truth -q -o big.h5\n"
                     f"( sleep {delay:.2f}; pkill -{signal.Signals(sig).name[3:]} -n -x sensornoise ) &")
            tags = self.check("signals", sub, c, w, [], ("out",), allow_signal=True, repro_extra=extra)
            if c.rc in (129, 130, 143) and not c.timed_out:
                expect_rc = {signal.SIGINT: 130, signal.SIGTERM: 143, signal.SIGHUP: 129}[sig]
                if c.rc != expect_rc:
                    self.flag("signals", sub, c, w, "CRASH", f"exit {c.rc} after {signal.Signals(sig).name}")
        elif kind == "sig_simulate":
            sig = rng.choice([signal.SIGINT, signal.SIGTERM])
            delay = rng.uniform(0.02, 1.5)
            argv = ["simulate", "--preset", "table1", "--duration", "200000", "--jobs", "1", "-q", "-o", "s.h5"]
            c = self.interrupt(argv, w, sig, delay)
            sub = f"sig_simulate:{signal.Signals(sig).name}@{delay:.2f}s"
            self.check("signals", sub, c, w, [], ("s.h5",), allow_signal=True,
                       repro_extra=f"( sleep {delay:.2f}; pkill -{signal.Signals(sig).name[3:]} -n -x sensornoise ) &")
        elif kind == "pair_simulate":
            argvs = [["simulate", "--preset", "table1", "--duration", "500", "--seed", str(s), "-q", "-o", "same.h5"]
                     for s in (1, 2)]
            ps = [self.start(a, w) for a in argvs]
            cs = [self.finish(p) for p in ps]
            for c in cs:
                self.check("signals", "pair_simulate", c, w, [], ())
            self.check_pair("pair_simulate", cs, w, "same.h5")
        else:
            self.link("rec.h5", w)
            self.link("foreign.h5", w)
            argvs = [["run", "rec.h5", "-o", "same_out"], ["run", "foreign.h5", "-o", "same_out"]]
            if rng.random() < 0.5:
                argvs.reverse()
            ps = [self.start(a, w) for a in argvs]
            cs = [self.finish(p) for p in ps]
            for c in cs:
                self.check("signals", "pair_run", c, w, [], ())
            self.check_pair("pair_run", cs, w, "same_out")
        self.done(w)

    def flag(self, cat, sub, c, w, tag, why, inputs=()):
        self.stats[cat][tag] += 1
        self.record(cat, sub, c, w, list(inputs), tag, why, None)

    def check_pair(self, sub, cs, w, out):
        rcs = sorted(c.rc for c in cs)
        path = os.path.join(w, out)
        if rcs != [0, 3]:
            self.flag("signals", sub, cs[0], w, "RACE", f"exit codes {rcs}, expected one 0 and one 3; "
                      f"stderr {[c.stderr.strip()[:200] for c in cs]}")
            return
        winner = cs[0] if cs[0].rc == 0 else cs[1]
        try:
            if out.endswith(".h5"):
                with h5py.File(path, "r") as f:
                    head = f["gyro"][:5]
                seed = int(winner.argv[winner.argv.index("--seed") + 1])
                if not np.array_equal(head, self.refs[seed]):
                    self.flag("signals", sub, winner, w, "RACE", "same.h5 is not the winner's output")
            else:
                with open(os.path.join(path, "results.json")) as f:
                    r = json.load(f)
                txt = json.dumps(r)
                src = winner.argv[1]
                other = "foreign.h5" if src == "rec.h5" else "rec.h5"
                if src not in txt or ('"' + other) in txt:
                    self.flag("signals", sub, winner, w, "RACE", f"results.json does not name only {src}")
                for n in ("params.yaml", "report.html"):
                    if not os.path.exists(os.path.join(path, n)):
                        self.flag("signals", sub, winner, w, "HALF", f"same_out/{n} missing")
        except Exception as e:  # noqa: BLE001
            self.flag("signals", sub, winner, w, "HALF", f"{out} unreadable: {type(e).__name__}: {e}")

    # ==========================================================================================
    def go(self):
        self.prepare()
        weights = {"corrupt": 0.30, "crafted": 0.25, "csv": 0.13, "yaml": 0.20, "signals": 0.12}
        fn = {"corrupt": self.t_corrupt, "crafted": self.t_crafted, "csv": self.t_csv, "yaml": self.t_yaml,
              "signals": self.t_signals}
        while self.commands < self.target:
            cat = self.rng.choices(list(weights), list(weights.values()))[0]
            self.stats[cat]["runs"] += 1
            try:
                fn[cat]()
            except Exception as e:  # noqa: BLE001 - a harness problem must not end the campaign
                self.harness_errors += 1
                print(f"  harness error in {cat}: {type(e).__name__}: {e}", flush=True)
            if self.commands % 50 < 3:
                print(f"  ... {self.commands} commands, {time.monotonic() - self.t0:.0f} s, "
                      f"{len(self.problems)} distinct problems", flush=True)
        return self.report()

    def report(self):
        cols = [("runs", "runs"), ("commands", "cmds"), ("CRASH", "crash"), ("HANG", "hang"), ("STDERR", ">1line"),
                ("BADTEXT", "badtext"),
                ("DIAG", "diag"), ("LEFTOVER", "leftover"), ("PWNED", "executed"), ("HALF", "lost/half"),
                ("EXIT2", "exit2"), ("ACCEPTED", "accepted"), ("RACE", "race")]
        print()
        print(f"{'category':10}" + "".join(f"{h:>9}" for _, h in cols) + f"{'maxRSS':>9}")
        tot = collections.Counter()
        for cat in CATS:
            s = self.stats[cat]
            tot.update(s)
            print(f"{cat:10}" + "".join(f"{s[k]:>9}" for k, _ in cols) + f"{self.rss_max[cat] // 1024:>7}MB")
        print(f"{'total':10}" + "".join(f"{tot[k]:>9}" for k, _ in cols))
        print(f"\n(wrong exit codes = exit2 + accepted + crash; 'executed' = PWNED files)")
        print(f"harness errors (test skipped): {self.harness_errors}")
        print(f"{self.commands} commands ({self.min_commands} of them minimisation re-runs) in "
              f"{time.monotonic() - self.t0:.0f} s; {len(self.problems)} distinct problems; findings in "
              f"{self.findings_dir}")
        print()
        for p in self.problems.values():
            print(f"#{p['n']:02d} {p['tag']:8} {p['cat']}/{p['sub']}  x{p['count']}  exit {p['rc']}")
            print(f"    why:    {p['why'][:300]}")
            print(f"    cmd:    sensornoise {' '.join(shq(a) for a in p['argv'])[:300]}")
            print(f"    stderr: {p['stderr'].strip()[:500]!r}")
            print(f"    repro:  {p['dir']}/repro.sh")
        with open(os.path.join(self.findings_dir, "summary.json"), "w") as f:
            json.dump({"commands": self.commands, "seconds": time.monotonic() - self.t0,
                       "stats": {c: dict(self.stats[c]) for c in CATS},
                       "problems": [{k: v for k, v in p.items()} for p in self.problems.values()]}, f, indent=1)
        return 1 if self.problems else 0


def snapshot_exe(src, dst):
    """Copy src once it has been stable (same size and mtime) for 2 s; return a description."""
    import hashlib
    deadline = time.monotonic() + 300
    while True:
        try:
            st1 = os.stat(src)
            time.sleep(2)
            st2 = os.stat(src)
            if (st1.st_size, st1.st_mtime_ns) == (st2.st_size, st2.st_mtime_ns) and os.access(src, os.X_OK):
                shutil.copy2(src, dst)
                if os.stat(src).st_mtime_ns == st2.st_mtime_ns:
                    break
        except OSError:
            pass
        if time.monotonic() > deadline:
            raise SystemExit(f"{src} never stable for 2 s")
        time.sleep(1)
    os.chmod(dst, 0o755)
    h = hashlib.sha256(open(dst, "rb").read()).hexdigest()[:16]
    return f"{src} (mtime {time.strftime('%H:%M:%S', time.gmtime(st2.st_mtime))} UTC, sha256 {h}...)"


def apply_muts(data, muts):
    b = bytearray(data)
    for m in muts:
        if m[0] == "x" and m[1] < len(b):
            b[m[1]] ^= m[2]
        elif m[0] == "z":
            b[m[1]:m[1] + m[2]] = bytes(len(b[m[1]:m[1] + m[2]]))
    for m in muts:
        if m[0] == "t":
            del b[m[1]:]
    return bytes(b)


def shq(s):
    if re.fullmatch(r"[A-Za-z0-9_./=:,+-]+", s):
        return s
    return "'" + s.replace("'", "'\\''") + "'"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", required=True)
    ap.add_argument("--runs", type=int, default=600, help="tool commands to execute")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--workdir", default=None)
    ap.add_argument("--findings", default="/tmp/campaign-findings")
    ap.add_argument("--keep", action="store_true", help="keep every run's folder")
    a = ap.parse_args()
    if not os.access(a.exe, os.X_OK):
        ap.error(f"{a.exe} is not executable")
    if a.workdir:
        os.makedirs(a.workdir, exist_ok=True)
    if os.path.isdir(a.findings):
        shutil.rmtree(a.findings)
    os.makedirs(a.findings)
    c = Campaign(a)
    print(f"campaign: {c.root} (seed {a.seed}, {a.runs} commands); testing a copy of {c.exe_info}", flush=True)
    try:
        rc = c.go()
    finally:
        if not a.keep:
            shutil.rmtree(os.path.join(c.root, "cache"), ignore_errors=True)
    sys.exit(rc)


if __name__ == "__main__":
    main()
