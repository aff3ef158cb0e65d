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
