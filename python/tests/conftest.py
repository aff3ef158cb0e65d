"""Shared fixtures: the sgfpt executable and source tree (set by ctest; python/CMakeLists.txt),
and small descriptors."""

import copy
import csv
import os
import subprocess

import numpy as np
import pytest

SOURCE = os.environ.get("SGFPT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("SGFPT_EXE", os.path.join(SOURCE, "build", "release", "sgfpt"))

PAPER = ["affine_nonadaptive", "affine_adaptive", "soft_nonadaptive", "soft_adaptive",
         "fully_soft_nonadaptive", "fully_soft_adaptive"]

# The fully soft adaptive case, short (as tests/suite_test_util.hpp's quick_base).
QUICK = {
    "name": "quick", "duration": 1.0,
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                   "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
    "controller": {"model": {"kind": "fully_soft"},
                   "adaptation": {"kind": "sgfpt", "A": -8.0, "tuner": {"kind": "forgetting_buffer"}}},
    "integrator": {"kind": "euler", "step": 1e-4}, "metrics": {"from": 0.5},
    "output": {"every": 100},
}


def quick(duration=1.0, every=100, **changes):
    d = copy.deepcopy(QUICK)
    d["duration"] = duration
    d["output"]["every"] = every
    d.update(changes)
    return d


def sgfpt_cli(*args, cwd=None, check=True):
    """Runs the sgfpt executable; returns the CompletedProcess."""
    r = subprocess.run([EXE, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"sgfpt {' '.join(map(str, args))}: exit {r.returncode}\n{r.stderr}")
    return r


def read_series_exactly(path):
    """series.csv by the csv module and float(): an exact parse independent of pandas."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(v) for v in row] for row in rows[1:]], dtype=np.float64)


def same_bits(a, b):
    a, b = np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.fixture
def paper_dir():
    return os.path.join(SOURCE, "experiments", "paper")
