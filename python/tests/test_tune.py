"""sgfpt.tune / load_tune against `sgfpt tune`'s files (docs/tuning.md).

The problem is docs/tuning.md's worked example: the computed-torque law with the exact model,
started on the nominal velocity with a position error; its error integral is a quadratic in the
initial position, minimal on the nominal trajectory q(0) = (0.9, 0) (tests/test_tune.cpp)."""

import copy
import json
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pandas as pd
import pytest

import sgfpt
from conftest import sgfpt_cli

QUAD = {
    "name": "quad",
    "scenarios": {"name": "sc", "experiments": [{
        "name": "exact", "duration": 3.0,
        "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                       "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
        "controller": {"model": {"kind": "exact"}, "adaptation": {"kind": "none"}},
        "integrator": {"kind": "euler", "step": 1e-4},
        "initial_state": {"q": [0.9, 0.0], "qdot": [0.36, 0.45]}, "metrics": {"from": 0.0}}]},
    "parameters": {"/initial_state/q/0": {"low": 0.5, "high": 1.3, "start": 0.7},
                   "/initial_state/q/1": {"low": -0.4, "high": 0.3, "start": 0.2}},
    "objective": {"metric": "ise", "joints": "sum"},
    "optimizer": {"kind": "bobyqa", "evaluations": 60},
}

FILES = ("tune.json", "history.csv", "best.json", "tuned.suite.json")


def quad(kind="bobyqa", evaluations=60, duration=3.0, **changes):
    t = copy.deepcopy(QUAD)
    t["optimizer"] = {"kind": kind, "evaluations": evaluations}
    t["scenarios"]["experiments"][0]["duration"] = duration
    t.update(changes)
    return t


def lambda_tune(kind="grid", evaluations=3):
    """Λ in [1, 5] with the error integral as objective: it falls with Λ (0.75 e0²/Λ), so the best
    Λ is the top of the range, at its bound."""
    t = quad(kind, evaluations)
    t["scenarios"]["experiments"][0]["initial_state"]["q"] = [0.8, 0.1]
    t["parameters"] = {"/kinematics/lambda": {"low": 1.0, "high": 5.0}}
    return t


def write(tmp_path, name, descriptor):
    (tmp_path / name).write_text(json.dumps(descriptor))
    return tmp_path / name


def test_tune_finds_the_minimiser_with_the_files_and_progress_of_the_cli(tmp_path, capfd):
    file = write(tmp_path, "t.json", quad())
    cli = sgfpt_cli("tune", file, "--out", tmp_path / "cli", "-j", "1")
    capfd.readouterr()
    r = sgfpt.tune(file, tmp_path / "py", jobs=2)
    progress = capfd.readouterr().err
    for f in FILES:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    # The progress lines are the CLI's (its stderr holds nothing else here).
    assert progress == cli.stderr and progress.startswith("quad: evaluation 1/60: objective ")
    assert r.feasible and r.at_bound == []
    assert r.best["/initial_state/q/0"] == pytest.approx(0.9, abs=2e-4)
    assert r.best["/initial_state/q/1"] == pytest.approx(0.0, abs=2e-4)
    assert r.objective < 1e-6  # the discretisation's own error: far below the start's
    assert 1 <= r.evaluations <= 60 and r.evaluations == len(r.history)
    h = r.history
    assert list(h.columns) == ["evaluation", "/initial_state/q/0", "/initial_state/q/1", "objective",
                               "n_failed", "feasible"]
    assert list(h["evaluation"]) == list(range(1, r.evaluations + 1))
    assert h["feasible"].dtype == bool and h["n_failed"].dtype == np.int64
    i = int(h["objective"].idxmin())
    assert h["objective"][i] == r.objective and h["/initial_state/q/0"][i] == r.best["/initial_state/q/0"]
    assert (h.loc[0, "/initial_state/q/0"], h.loc[0, "/initial_state/q/1"]) == (0.7, 0.2)  # the start as given
    # The tuned suite holds the best values.
    q = r.tuned_suite["experiments"][0]["initial_state"]["q"]
    assert q == [r.best["/initial_state/q/0"], r.best["/initial_state/q/1"]]
    # A dict and JSON text give the same directory as the file.
    for name, d in (("dict", json.loads(file.read_text())), ("text", file.read_text())):
        sgfpt.tune(d, tmp_path / name, progress=False)
        for f in FILES:
            assert (tmp_path / name / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), (name, f)
    assert capfd.readouterr().err == ""  # progress=False


def test_no_evaluation_feasible_returns_no_best_and_warns(tmp_path):
    t = quad("nelder_mead", 6)
    t["constraints"] = [{"metric": "max_abs_torque_run", "at_most": 1e-9}]
    with pytest.warns(RuntimeWarning, match="^quad: no evaluation was feasible$"):
        r = sgfpt.tune(t, tmp_path / "o", progress=False)
    assert r.best is None and r.objective is None and not r.feasible and r.tuned_suite is None
    assert r.evaluations == len(r.history) >= 1
    assert np.isinf(r.history["objective"]).all() and not r.history["feasible"].any()
    c = r.history["constraint_1_max_abs_torque_run"]
    assert c.dtype == np.float64 and (c > 1e-9).all()
    assert not (tmp_path / "o" / "tuned.suite.json").exists()


def test_a_best_at_its_bound_warns_and_require_interior_raises(tmp_path):
    with pytest.warns(RuntimeWarning, match=r"the best /kinematics/lambda lies within 1 % of its range's bound"):
        r = sgfpt.tune(lambda_tune(), tmp_path / "warned", progress=False)
    assert r.at_bound == ["/kinematics/lambda"] and r.best == {"/kinematics/lambda": 5.0}
    with pytest.raises(sgfpt.TuneAtBound, match="/kinematics/lambda") as e:
        sgfpt.tune(lambda_tune(), tmp_path / "raised", progress=False, require_interior=True)
    assert isinstance(e.value, RuntimeError) and e.value.result.at_bound == ["/kinematics/lambda"]
    # The directory is complete, as the CLI leaves it when it exits 3.
    assert (tmp_path / "raised" / "best.json").read_bytes() == (tmp_path / "warned" / "best.json").read_bytes()
    # An interior optimum passes require_interior.
    assert sgfpt.tune(quad(), tmp_path / "interior", progress=False, require_interior=True).at_bound == []


@pytest.mark.parametrize("pointer,edit", [
    ("/parameters/~1initial_state~1q~10/high", lambda t: t["parameters"]["/initial_state/q/0"].update(high=0.5)),
    ("/optimizer/kind", lambda t: t["optimizer"].update(kind="lbfgs")),
    ("/parameters/~1controller~1nope", lambda t: t["parameters"].update({"/controller/nope": {"low": 0, "high": 1}})),
    ("/optimiser", lambda t: t.update(optimiser=1)),
])
def test_bad_input_is_a_descriptor_error_at_its_pointer_with_nothing_written(tmp_path, pointer, edit):
    t = quad()
    edit(t)
    for given in (t, json.dumps(t), write(tmp_path, "bad.json", t)):
        with pytest.raises(sgfpt.DescriptorError) as e:
            sgfpt.tune(given, tmp_path / "out", progress=False)
        assert pointer in [p for p, _ in e.value.errors], e.value.errors
        assert not (tmp_path / "out").exists()


def test_a_wrong_use_of_out_is_refused_and_force_replaces(tmp_path):
    out = tmp_path / "o"
    with pytest.warns(RuntimeWarning, match="within 1 %"):  # m = 2: the corners, at the bounds
        first = sgfpt.tune(quad("grid", 4), out, progress=False)
    before = {f: (out / f).read_bytes() for f in FILES}
    with pytest.raises(sgfpt.OutputRefused, match="exists"):
        sgfpt.tune(quad("grid", 9), out, progress=False)
    assert {f: (out / f).read_bytes() for f in FILES} == before  # untouched
    with pytest.raises(ValueError, match="exclude"):
        sgfpt.tune(quad("grid", 9), out, progress=False, resume=True, force=True)
    # resume with another descriptor: not this tune's.
    with pytest.raises(sgfpt.OutputRefused, match="not this tune's descriptor"):
        sgfpt.tune(quad("grid", 9), out, progress=False, resume=True)
    # Neither resume nor force into a directory that is not a tune's.
    sgfpt.run_suite({"name": "s", "experiments": [QUAD["scenarios"]["experiments"][0]]}, tmp_path / "suite",
                    progress=False)
    with pytest.raises(sgfpt.OutputRefused):
        sgfpt.tune(quad("grid", 4), tmp_path / "suite", progress=False, force=True)
    with pytest.raises(sgfpt.OutputRefused, match="not a tune directory"):
        sgfpt.tune(quad("grid", 4), tmp_path / "suite", progress=False, resume=True)
    assert not (tmp_path / "suite" / "history.csv").exists()
    # force replaces the tune with another.
    second = sgfpt.tune(quad("grid", 9), out, progress=False, force=True)
    assert (first.evaluations, second.evaluations) == (4, 9)  # m = 2 for 2 parameters, then m = 3
    assert json.loads((out / "tune.json").read_text())["optimizer"]["evaluations"] == 9
    assert len(sgfpt.load_tune(out).history) == 9
    assert not [e for e in os.listdir(tmp_path) if ".tmp-" in e]


def test_resume_completes_a_cut_history_to_the_same_bytes(tmp_path):
    t = quad("sbplx", 25)
    whole = sgfpt.tune(t, tmp_path / "whole", progress=False)
    text = (tmp_path / "whole" / "history.csv").read_text()
    # Resuming a complete directory changes nothing.
    again = sgfpt.tune(t, tmp_path / "whole", progress=False, resume=True)
    assert (tmp_path / "whole" / "history.csv").read_text() == text
    pd.testing.assert_frame_equal(again.history, whole.history)
    # Cut as a killed tune leaves it: three rows and half a fourth, no best.json.
    sgfpt.tune(t, tmp_path / "cut", progress=False)
    cut = sum(len(line) for line in text.splitlines(keepends=True)[:4])
    (tmp_path / "cut" / "history.csv").write_text(text[:cut + 5])
    os.remove(tmp_path / "cut" / "best.json")
    with pytest.raises(FileNotFoundError):
        sgfpt.load_tune(tmp_path / "cut")
    r = sgfpt.tune(t, tmp_path / "cut", progress=False, resume=True)
    for f in FILES:
        assert (tmp_path / "cut" / f).read_bytes() == (tmp_path / "whole" / f).read_bytes(), f
    assert r.best == whole.best and r.evaluations == whole.evaluations
    # Rows past the tune's end are refused, not kept.
    (tmp_path / "cut" / "history.csv").write_text(text + f"{whole.evaluations + 1},0.9,0,1,0,true\n")
    with pytest.raises(sgfpt.OutputRefused, match="not this tune's"):
        sgfpt.tune(t, tmp_path / "cut", progress=False, resume=True)


INTERRUPTED = """
import sys, json, sgfpt
try:
    sgfpt.tune(json.loads(sys.argv[1]), sys.argv[2], jobs=1, progress=False, force=sys.argv[3] == "force")
    print("finished")
except KeyboardInterrupt as e:
    print("KeyboardInterrupt:", e)
    sys.exit(7)
"""


def rows(file):
    return file.read_text().count("\n") if file.exists() else 0


def interrupt(tmp_path, t, out, force, started):
    """Runs tune(t, out) in a Python process, SIGINT once started() holds; its stdout."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    p = subprocess.Popen([sys.executable, "-c", INTERRUPTED, json.dumps(t), str(out), "force" if force else "-"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        end = time.monotonic() + 120
        while not started() and time.monotonic() < end and p.poll() is None:
            time.sleep(0.005)
        p.send_signal(signal.SIGINT)
        stdout, stderr = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 7, (stdout, stderr)
    assert "KeyboardInterrupt: interrupted by SIGINT" in stdout, stdout
    return stdout


def test_ctrl_c_keeps_the_history_and_resume_gives_the_whole(tmp_path):
    t = quad("nelder_mead", 30, duration=20.0)  # tens of ms an evaluation
    history = tmp_path / "cut" / "history.csv"
    out = interrupt(tmp_path, t, tmp_path / "cut", False, lambda: rows(history) >= 4)
    assert "history.csv keeps the evaluations made; tune(..., resume=True) continues it" in out, out
    kept = rows(history)
    assert 4 <= kept < 31  # the header and at least three rows; stopped before the end
    assert not (tmp_path / "cut" / "best.json").exists()
    r = sgfpt.tune(t, tmp_path / "cut", progress=False, resume=True)
    sgfpt.tune(t, tmp_path / "whole", progress=False)
    for f in FILES:
        assert (tmp_path / "cut" / f).read_bytes() == (tmp_path / "whole" / f).read_bytes(), f
    assert r.evaluations >= kept - 1


def test_ctrl_c_of_a_forced_replacement_leaves_the_old_tune(tmp_path):
    out = tmp_path / "o"
    sgfpt.tune(quad("grid", 9), out, progress=False)
    before = {f: (out / f).read_bytes() for f in FILES}
    staged = lambda: any(e.startswith(".o.tmp-") and rows(tmp_path / e / "history.csv") >= 3
                         for e in os.listdir(tmp_path))
    said = interrupt(tmp_path, quad("nelder_mead", 30, duration=20.0), out, True, staged)
    assert "is left as it was" in said, said
    assert {f: (out / f).read_bytes() for f in FILES} == before
    assert not [e for e in os.listdir(tmp_path) if ".tmp-" in e]  # the replacement removed


def test_the_gil_is_released_while_a_tune_runs(tmp_path):
    out = tmp_path / "o"
    done, failure = threading.Event(), []

    def work():
        try:
            sgfpt.tune(quad("nelder_mead", 30, duration=10.0), out, jobs=1, progress=False)
        except BaseException as e:  # noqa: B902 — reported below
            failure.append(e)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    during = 0  # counted only while the tune runs: history.csv there, best.json not yet
    while not done.is_set():
        if (out / "history.csv").exists() and not (out / "best.json").exists() and not done.is_set():
            during += 1
    t.join()
    assert not failure, failure
    assert during > 0


def test_the_batch_engine_and_the_figure(tmp_path):
    """engine="batch" gives the CLI's --engine batch bytes on any jobs, and the convergence
    figure's data are written beside the history as the CLI writes them."""
    t = quad("sbplx", 12)
    exp = t["scenarios"]["experiments"][0]
    t["scenarios"]["experiments"] = [dict(copy.deepcopy(exp), name=f"m{i}", plant={"kind": "pendulum", "m": m})
                                     for i, m in enumerate((0.45, 0.5, 0.55))]
    path = write(tmp_path, "b.json", t)
    one = sgfpt.tune(t, tmp_path / "p1", jobs=1, progress=False, engine="batch")
    two = sgfpt.tune(t, tmp_path / "p2", jobs=2, progress=False, engine="batch")
    assert (tmp_path / "p1" / "history.csv").read_bytes() == (tmp_path / "p2" / "history.csv").read_bytes()
    pd.testing.assert_frame_equal(one.history, two.history)
    cli = sgfpt_cli("tune", str(path), "--out", str(tmp_path / "c"), "-q", "-j", "1", "--engine", "batch")
    assert cli.returncode == 0, cli.stderr
    for f in FILES + ("convergence.dat", "convergence.gp"):
        assert (tmp_path / "p1" / f).read_bytes() == (tmp_path / "c" / f).read_bytes(), f
    with pytest.raises(ValueError, match="engine"):
        sgfpt.tune(t, tmp_path / "p3", engine="simd")
    assert not (tmp_path / "p3").exists()
