"""Reading a FIFO where a file belongs is refused, not waited on; a closed stderr does not stop a
suite's progress; Ctrl-C during a resumed suite's statistics stops it at once."""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import sgfpt
from conftest import quick


class Unblocker:
    """Opens `fifo` for writing as soon as a reader waits on it, and closes it (the reader then
    sees an empty file): a read that blocks on the FIFO ends in ms instead of hanging the test."""

    def __init__(self, fifo):
        self.fifo, self.done = fifo, threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self.done.is_set():
            try:
                os.close(os.open(self.fifo, os.O_WRONLY | os.O_NONBLOCK))
            except OSError:  # ENXIO: nobody reads it
                time.sleep(0.002)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.done.set()
        self.thread.join()


def fifo_instead_of(file):
    os.remove(file)
    os.mkfifo(file)
    return file


def test_load_suite_and_load_run_refuse_a_fifo(tmp_path):
    suite = {"name": "s", "grid": {"name": "g", "base": quick(0.05, 10), "parameters": {"/kinematics/lambda": [2, 3]}}}
    sgfpt.run_suite(suite, tmp_path / "s", progress=False)
    for name in ("summary.csv", "suite.json"):
        saved = (tmp_path / "s" / name).read_bytes()
        fifo = fifo_instead_of(tmp_path / "s" / name)
        with Unblocker(fifo), pytest.raises(OSError, match=f"cannot read '{fifo}': it is a FIFO \\(named pipe\\); "
                                                           "expected a regular file"):
            sgfpt.load_suite(tmp_path / "s")
        os.remove(fifo)
        (tmp_path / "s" / name).write_bytes(saved)
    run = tmp_path / "s" / "g-0000"
    for name in ("series.csv", "summary.json", "experiment.json"):
        saved = (run / name).read_bytes()
        fifo = fifo_instead_of(run / name)
        with Unblocker(fifo), pytest.raises(OSError, match="it is a FIFO"):
            sgfpt.load_run(run)
        os.remove(fifo)
        (run / name).write_bytes(saved)
    assert sgfpt.load_run(run).summary["status"] == "ok"


SCRIPT = """
import json, os, sys, sgfpt
suite, out, what = sys.argv[1], sys.argv[2], sys.argv[3]
try:
    frame = sgfpt.run_suite(suite, out, jobs=1, progress=True, resume=(what == "resume"))
    print("finished", len(frame))
except KeyboardInterrupt as e:
    print("KeyboardInterrupt:", e)
    sys.exit(7)
"""


def start(suite, out, what, **kw):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    return subprocess.Popen([sys.executable, "-c", SCRIPT, str(suite), str(out), what],
                            stdout=subprocess.PIPE, text=True, env=env, **kw)


def grid(n):
    base = quick(0.01, 10)
    base["integrator"]["step"] = 1e-3
    base["metrics"]["from"] = 0.0
    base["output"]["format"] = "none"
    return {"name": "many", "grid": {"name": "g", "base": base,
                                     "parameters": {"/kinematics/lambda": [2 + 0.001 * i for i in range(n)]}}}


def test_a_closed_stderr_does_not_stop_run_suite(tmp_path):
    # Python ignores SIGPIPE: the progress line on the closed pipe failed, and the suite with it.
    (tmp_path / "s.json").write_text(json.dumps(grid(30)))
    p = start(tmp_path / "s.json", tmp_path / "out", "run", stderr=subprocess.PIPE)
    p.stderr.close()
    out, _ = p.communicate(timeout=120)
    assert p.returncode == 0 and "finished 30" in out, out


def test_ctrl_c_stops_a_resume_while_its_statistics_are_computed(tmp_path):
    # 2500 complete runs: the resume's summary.csv (the same text) then stats.csv's bootstrap
    # intervals, seconds that a KeyboardInterrupt waited for.
    (tmp_path / "s.json").write_text(json.dumps(grid(2500)))
    sgfpt.run_suite(tmp_path / "s.json", tmp_path / "out", progress=False)
    out = tmp_path / "out"
    summary, stats = (out / "summary.csv").read_bytes(), (out / "stats.csv").read_bytes()
    inode = os.stat(out / "summary.csv").st_ino

    def summary_done():  # its new text complete, in its temporary file or (before the fix) in place
        if os.stat(out / "summary.csv").st_ino != inode:
            return True
        for e in os.scandir(out):
            try:
                if e.name.startswith(".summary.csv.tmp") and e.stat().st_size == len(summary):
                    return True
            except FileNotFoundError:
                pass
        return False

    p = start(tmp_path / "s.json", out, "resume", stderr=subprocess.DEVNULL)
    end = time.monotonic() + 120
    while not summary_done() and time.monotonic() < end:
        time.sleep(0.002)
    p.send_signal(signal.SIGINT)
    signalled = time.monotonic()
    text, _ = p.communicate(timeout=120)
    assert p.returncode == 7, text
    assert time.monotonic() - signalled < 4.0  # polled by the interval's resamples, not after them
    assert "suite many stopped with 2500 of 2500 runs complete" in text, text
    assert (out / "summary.csv").read_bytes() == summary and (out / "stats.csv").read_bytes() == stats
    assert not [e for e in os.listdir(out) if ".tmp-" in e]
