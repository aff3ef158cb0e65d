"""run_suite / load_suite / run_accuracy / load_accuracy against the executable's files."""

import csv
import json
import math
import os
import threading

import numpy as np
import pandas as pd
import pytest

import sgfpt
from conftest import SOURCE, quick, sgfpt_cli


def failing_grid():
    # As tests/test_suite_cli.cpp's: three of the four runs diverge.
    return {"name": "f", "grid": {"base": quick(10.0, 100), "parameters": {
        "/controller/adaptation/A": [-4, 4], "/kinematics/lambda": [4, 16]}}}


def read_csv_exactly(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_load_suite_of_a_suite_with_failed_runs(tmp_path):
    frame = sgfpt.run_suite(failing_grid(), tmp_path / "o", jobs=2, progress=False)
    header, rows = read_csv_exactly(tmp_path / "o" / "summary.csv")
    assert list(frame.columns) == header
    assert list(frame["run"]) == [r[0] for r in rows] == ["grid-0000", "grid-0001", "grid-0002", "grid-0003"]
    assert list(frame["status"]) == ["ok", "diverged", "diverged", "diverged"]
    assert isinstance(frame["status"].dtype, pd.CategoricalDtype)
    assert isinstance(frame["block"].dtype, pd.CategoricalDtype)
    assert str(frame["sample"].dtype) == "Int64" and list(frame["sample"]) == [0, 1, 2, 3]
    assert list(frame["/controller/adaptation/A"]) == [-4, -4, 4, 4]
    assert list(frame["/kinematics/lambda"]) == [4, 16, 4, 16]
    assert frame["/kinematics/lambda"].dtype.kind in "if"
    assert str(frame["integrator_steps"].dtype) == "Int64"
    # Every number is the one written, exactly; an empty cell is NaN.
    for i, row in enumerate(rows):
        for c, text in zip(header, row):
            if c.startswith(("max_abs_error", "rms_error", "iae", "effort", "wall_time_s")):
                v = frame[c].iloc[i]
                assert (math.isnan(v) and text == "") or v == float(text), (c, text, v)
    assert frame.attrs["path"] == os.fspath(tmp_path / "o")


def test_run_suite_equals_the_cli(tmp_path):
    suite = {"name": "s", "monte_carlo": {"base": quick(0.3, 10), "samples": 4, "seed": 3,
             "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}}}}
    (tmp_path / "s.suite.json").write_text(json.dumps(suite))
    sgfpt_cli("suite", tmp_path / "s.suite.json", "--out", tmp_path / "cli", "-q", "-j", "1")
    py = sgfpt.run_suite(tmp_path / "s.suite.json", tmp_path / "py", jobs=1, progress=False)
    cli = sgfpt.load_suite(tmp_path / "cli")
    pd.testing.assert_frame_equal(py.drop(columns="wall_time_s"), cli.drop(columns="wall_time_s"))
    for run in py["run"]:
        a, b = ((tmp_path / d / run / "series.csv").read_bytes() for d in ("py", "cli"))
        assert a == b, run
    assert (tmp_path / "py" / "stats.csv").read_bytes() == (tmp_path / "cli" / "stats.csv").read_bytes()


def test_run_suite_engine_batch_equals_the_cli(tmp_path):
    suite = {"name": "s", "monte_carlo": {"base": quick(0.3, 10), "samples": 5, "seed": 3,
             "parameters": {"/plant/m": {"uniform": [0.4, 0.6]}}}}
    (tmp_path / "s.suite.json").write_text(json.dumps(suite))
    sgfpt_cli("suite", tmp_path / "s.suite.json", "--out", tmp_path / "cli", "-q", "--engine", "batch")
    py = sgfpt.run_suite(tmp_path / "s.suite.json", tmp_path / "py", progress=False, engine="batch")
    cli = sgfpt.load_suite(tmp_path / "cli")
    pd.testing.assert_frame_equal(py.drop(columns="wall_time_s"), cli.drop(columns="wall_time_s"))
    for run in py["run"]:
        a, b = ((tmp_path / d / run / "series.csv").read_bytes() for d in ("py", "cli"))
        assert a == b, run
    with pytest.raises(ValueError, match="engine"):
        sgfpt.run_suite(suite, tmp_path / "x", progress=False, engine="gpu")
    assert not (tmp_path / "x").exists()


def test_resume_and_force(tmp_path):
    suite = {"name": "s", "experiments": [quick(0.05, 10)]}
    sgfpt.run_suite(suite, tmp_path / "o", progress=False, jobs=0)  # 0: every core, as -j 0
    with pytest.raises(sgfpt.SgfptError):
        sgfpt.run_suite(suite, tmp_path / "o", progress=False)
    assert len(sgfpt.run_suite(suite, tmp_path / "o", resume=True, progress=False)) == 1
    assert len(sgfpt.run_suite(suite, tmp_path / "o", force=True, progress=False)) == 1


def test_the_gil_is_released_while_a_suite_runs(tmp_path):
    out = tmp_path / "o"
    suite = {"name": "g", "grid": {"base": quick(50.0, 1000),
             "parameters": {"/kinematics/lambda": [2, 3, 4, 5, 6, 7]}}}
    done = threading.Event()
    failure = []

    def work():
        try:
            sgfpt.run_suite(suite, out, jobs=1, progress=False)
        except BaseException as e:  # noqa: B902 — reported below
            failure.append(e)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    # Counted only while the suite is running: its directory exists (made inside the C++ call)
    # and summary.csv (written at its end, inside the call) does not. Holding the GIL, the call
    # would leave no such moment to this thread.
    during = 0
    while not done.is_set():
        if out.is_dir() and not (out / "summary.csv").exists() and not done.is_set():
            during += 1
    t.join()
    assert not failure, failure
    assert during > 0
    assert (out / "summary.csv").exists()


def test_run_accuracy_and_load_accuracy(tmp_path):
    study = {"name": "a", "experiment": quick(0.2, 1),
             "candidates": [{"kind": "euler", "steps": [2e-4, 1e-4]}, {"kind": "rk4", "steps": [2e-4, 1e-4]}]}
    (tmp_path / "a.json").write_text(json.dumps(study))
    sgfpt_cli("accuracy", tmp_path / "a.json", "--out", tmp_path / "cli", "-q", "--no-timings")
    acc = sgfpt.run_accuracy(tmp_path / "a.json", tmp_path / "py", progress=False, timings=False,
                             figures=False)
    assert isinstance(acc, sgfpt.Accuracy)
    for f in ("accuracy.csv", "orders.csv", "failures.csv", "study.json"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    assert list(acc.accuracy["integrator"].unique()) == ["euler", "rk4"]
    assert set(acc.accuracy["mode"]) == {"closed_loop", "open_loop"}
    assert acc.study["name"] == "a" and "self_convergence" in json.dumps(acc.reference)
    assert len(acc.failures) == 0
    assert not (tmp_path / "py" / "work_precision.png").exists()
    back = sgfpt.load_accuracy(tmp_path / "cli")
    pd.testing.assert_frame_equal(back.accuracy, acc.accuracy)
