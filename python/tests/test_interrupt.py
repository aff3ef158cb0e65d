"""Ctrl-C: run_suite and run stop cleanly with KeyboardInterrupt; the suite resumes."""

import json
import os
import signal
import subprocess
import sys
import time

import sgfpt
from conftest import quick

SCRIPT = """
import sys, sgfpt, json
what, arg, out = sys.argv[1], sys.argv[2], sys.argv[3]
open(out + ".started", "w").close()  # imported: Python's SIGINT handler is in place
try:
    if what == "suite":
        sgfpt.run_suite(arg, out, jobs=1, progress=False)
    else:
        sgfpt.run(arg)
    print("finished")
except KeyboardInterrupt as e:
    print("KeyboardInterrupt:", e)
    if what == "run":  # the process goes on: the next call runs (the stop flag was cleared)
        short = json.load(open(arg))
        short["duration"] = 0.05
        print("after:", sgfpt.run(short).summary["status"])
    sys.exit(7)
"""


def start(tmp_path, what, arg):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    return subprocess.Popen([sys.executable, "-c", SCRIPT, what, str(arg), str(tmp_path / "out")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def eventually(ready, seconds=120):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if ready():
            return True
        time.sleep(0.005)
    return False


def complete_runs(out):
    return [e for e in os.listdir(out) if os.path.exists(os.path.join(out, e, "summary.json"))] \
        if os.path.isdir(out) else []


def test_ctrl_c_stops_a_suite_that_resume_completes(tmp_path):
    # One short run, then a long one (~0.25 s in Release) that the signal interrupts.
    suite = {"name": "slow", "grid": {"base": quick(0.05, 1000),
             "parameters": {"/duration": [0.05, 600, 0.06, 0.07]}}}
    (tmp_path / "s.json").write_text(json.dumps(suite))
    p = start(tmp_path, "suite", tmp_path / "s.json")
    assert eventually(lambda: len(complete_runs(tmp_path / "out")) >= 1)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 7, (out, err)
    assert "KeyboardInterrupt: interrupted by SIGINT: suite slow stopped with " in out, out
    assert "run_suite(..., resume=True) completes it" in out, out
    assert not (tmp_path / "out" / "summary.csv").exists()
    assert not [e for e in os.listdir(tmp_path / "out") if ".tmp-" in e]
    frame = sgfpt.run_suite(tmp_path / "s.json", tmp_path / "out", resume=True, progress=False)
    assert list(frame["status"]) == ["ok"] * 4


def test_ctrl_c_stops_a_run(tmp_path):
    (tmp_path / "long.json").write_text(json.dumps(quick(20000.0, 10000)))
    p = start(tmp_path, "run", tmp_path / "long.json")
    assert eventually(lambda: (tmp_path / "out.started").exists())
    time.sleep(0.3)  # the run is under way (it takes seconds)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 7, (out, err)
    assert "KeyboardInterrupt: interrupted by SIGINT: run quick stopped at t = " in out, out
    assert "after: ok" in out, out


def big_suite(n=1000):
    """A grid of n x n short runs: validating 10^6 of them takes a minute and more."""
    return {"name": "big", "grid": {"base": quick(0.05, 1000), "parameters": {
        "/kinematics/lambda": [2 + 0.001 * i for i in range(n)],
        "/controller/adaptation/A": [-8 - 0.001 * i for i in range(n)]}}}


def cpu_seconds(pid):
    """CPU seconds (user + system) the process has used: how far it is into its work."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_ctrl_c_stops_a_suite_while_its_runs_are_validated(tmp_path):
    (tmp_path / "big.json").write_text(json.dumps(big_suite()))
    p = start(tmp_path, "suite", tmp_path / "big.json")
    assert eventually(lambda: (tmp_path / "out.started").exists())
    assert eventually(lambda: cpu_seconds(p.pid) > 0.5)  # imported, and well into the validation
    p.send_signal(signal.SIGINT)
    signalled = time.monotonic()
    try:
        out, err = p.communicate(timeout=10)  # about a second; it used to take a minute and more
    finally:
        p.kill()
    assert time.monotonic() - signalled < 10
    assert p.returncode == 7, (out, err)
    assert "KeyboardInterrupt: interrupted by SIGINT: suite big stopped while its runs were validated; " \
           "nothing was written" in out, out
    assert not (tmp_path / "out").exists()


# A Ctrl-C interrupts the calls in flight and no later one. The main thread's long run is
# interrupted (Python runs signal handlers there); a second thread runs short runs meanwhile and
# after: at most its call in flight at the interrupt stops, and every later call of either thread
# runs to its end.
TWO_THREADS = """
import os, signal, sys, threading, time, json, sgfpt
short, long_ = json.loads(sys.argv[1]), json.loads(sys.argv[2])
interrupted, results, stop = threading.Event(), [], threading.Event()
def other():
    while not stop.is_set():
        try:
            sgfpt.run(short)
            results.append(("ok", interrupted.is_set()))
        except KeyboardInterrupt:
            results.append(("KeyboardInterrupt", interrupted.is_set()))
worker = threading.Thread(target=other, daemon=True)  # a failing main ends the process
worker.start()
threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    sgfpt.run(long_)
    print("the long run finished")
except KeyboardInterrupt as e:
    interrupted.set()
    print("main:", e)
later = [sgfpt.run(short).summary["status"] for _ in range(20)]
print("main after:", set(later))
time.sleep(0.5)
stop.set()
worker.join()
after = [r for r, late in results if late]
print("other after:", after.count("ok"), "ok,", after.count("KeyboardInterrupt"), "KeyboardInterrupt")
"""


def test_a_ctrl_c_interrupts_the_calls_in_flight_then_clears(tmp_path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    r = subprocess.run([sys.executable, "-c", TWO_THREADS, json.dumps(quick(0.05, 100)),
                        json.dumps(quick(20000.0, 10000))],
                       capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 0, (r.stdout, r.stderr)
    assert "main: interrupted by SIGINT: run quick stopped at t = " in r.stdout, r.stdout
    assert "main after: {'ok'}" in r.stdout, r.stdout
    line = next(x for x in r.stdout.splitlines() if x.startswith("other after:"))
    ok, interrupts = int(line.split()[2]), int(line.split()[4])
    assert ok >= 1 and interrupts <= 1, r.stdout


TO_DIR = """
import sys, json, numpy as np, pandas as pd, sgfpt
r = sgfpt.run(json.loads(sys.argv[1]))
r.series = pd.DataFrame(np.random.default_rng(1).random((300000, len(r.series.columns))), columns=r.series.columns)
try:
    r.to_dir(sys.argv[2])  # 100 MB of series.csv
    print("written")
except KeyboardInterrupt as e:
    print("KeyboardInterrupt:", e)
"""


def test_ctrl_c_stops_to_dir_and_nothing_is_written(tmp_path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    p = subprocess.Popen([sys.executable, "-c", TO_DIR, json.dumps(quick(0.05, 100)), str(tmp_path / "out")],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    staged = lambda: [e for e in os.listdir(tmp_path) if e.startswith(".out.tmp-")]
    try:
        assert eventually(lambda: staged() or p.poll() is not None)
        p.send_signal(signal.SIGINT)  # while the series is written
        out, err = p.communicate(timeout=60)
    finally:
        p.kill()
    assert "KeyboardInterrupt: interrupted by SIGINT: " in out and "was not written" in out, (out, err)
    assert not (tmp_path / "out").exists()
    assert not staged()
