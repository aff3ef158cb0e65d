"""Tuning (docs/tuning.md): sgfpt.tune, load_tune."""

import csv
import json
import os
import warnings

import numpy as np
import pandas as pd

from . import _sgfpt as _core
from ._errors import TuneAtBound
from ._source import integer as _integer
from ._source import path as _path
from ._source import regular_file as _regular_file
from ._source import source as _source


class TuneResult:
    """A tune directory as ``sgfpt tune`` writes it (docs/tuning.md, "Outputs").

    Attributes: ``history`` (history.csv as a DataFrame: ``evaluation`` int64, one float64
    column per parameter named by its pointer, ``objective`` float64 with inf for an infeasible
    evaluation, the ``constraint_<k>_<metric>`` columns float64 with NaN where no scenario ran
    ok, ``n_failed`` int64, ``feasible`` bool); from best.json ``best`` (dict pointer -> value of
    the best feasible evaluation, or None when none was feasible), ``objective`` (float or None),
    ``feasible`` (bool), ``at_bound`` (list of the pointers whose best value lies within 1 % of a
    bound), ``evaluations`` (int); ``tuned_suite`` (tuned.suite.json as a dict, or None when no
    evaluation was feasible); ``descriptor`` (tune.json as a dict); ``path``.
    """

    def __init__(self, path):
        self.path = _path(path, "the tune directory")
        with open(_regular_file(os.path.join(self.path, "best.json")), encoding="utf-8") as f:
            best = json.load(f)
        with open(_regular_file(os.path.join(self.path, "tune.json")), encoding="utf-8") as f:
            self.descriptor = json.load(f)
        self.feasible = bool(best["feasible"])
        self.best = dict(best["parameters"]) if self.feasible else None
        self.objective = best["objective"]
        self.at_bound = list(best["at_bound"])
        self.evaluations = int(best["evaluations"])
        tuned = os.path.join(self.path, "tuned.suite.json")
        self.tuned_suite = None
        if self.feasible:
            with open(_regular_file(tuned), encoding="utf-8") as f:
                self.tuned_suite = json.load(f)
        self.history = _history(os.path.join(self.path, "history.csv"))

    def __repr__(self):
        name = self.descriptor.get("name", "?") if isinstance(self.descriptor, dict) else "?"
        return (f"<sgfpt.TuneResult {name!r}: {self.evaluations} evaluations, best "
                f"{self.best!r}, objective {self.objective!r}>")


def _history(file):
    """history.csv typed: the doubles exactly as written ("inf" infinity, an empty cell NaN)."""
    with open(_regular_file(file), encoding="utf-8", newline="") as f:
        header = next(csv.reader(f))  # a pointer with a comma is quoted: kept whole
    types = {c: np.float64 for c in header}
    types.update(evaluation=np.int64, n_failed=np.int64, feasible=str)
    frame = pd.read_csv(file, dtype=types, keep_default_na=False, na_values={c: [""] for c in header
                        if c not in ("evaluation", "n_failed", "feasible")}, float_precision="round_trip")
    frame["feasible"] = frame["feasible"] == "true"
    return frame


def load_tune(out):
    """Reads a complete tune directory (history.csv, best.json, tune.json, tuned.suite.json) as a
    TuneResult. A stopped tune has no best.json yet: FileNotFoundError (tune(...,
    resume=True) completes it)."""
    return TuneResult(out)


def tune(descriptor, out, *, jobs=None, resume=False, force=False, progress=True,
         require_interior=False, engine="scalar"):
    """Tunes a law's parameters (docs/tuning.md) into the directory ``out``, as ``sgfpt tune``
    does — the same files, byte for byte — and returns its TuneResult (load_tune(out)).

    ``descriptor`` is a tune descriptor: a dict, a path or JSON text; it is validated before
    anything is written (DescriptorError with the pointers). ``jobs``: threads for an
    evaluation's scenarios (None or 0: every core; at most the scenarios; the result does not
    depend on it). ``resume``: continue the stopped tune in ``out`` (the same descriptor) to the
    result an uninterrupted one gives; ``force``: replace the tune in ``out`` (built beside it,
    swapped in when complete). ``progress``: a line per evaluation on the process's stderr.
    ``engine``: "scalar" or "batch" (an evaluation's batch-compatible scenarios in SIMD lanes, as
    ``sgfpt tune --engine batch``; its own digits, so resume on the same engine). The
    convergence figure is drawn as the CLI draws it (gnuplot on PATH; missing: a warning).

    No evaluation feasible: the result is returned with ``best`` None and ``feasible`` False,
    and a RuntimeWarning is issued (the CLI exits 3). A best parameter at its bound: a
    RuntimeWarning naming it; with ``require_interior`` TuneAtBound is raised instead, the
    directory written in full and the result in its ``result``.

    The GIL is released while it runs. Ctrl-C stops it within a control cycle and raises
    KeyboardInterrupt; history.csv keeps the evaluations made and ``resume=True`` continues.
    Raises OutputRefused for a wrong use of ``out`` (it exists without ``force``/``resume``, is
    not a tune directory of sgfpt's, is another tune's; nothing written), OSError when a file
    cannot be written.
    """
    if resume and force:
        raise ValueError("resume and force exclude each other")
    if engine not in ("scalar", "batch"):
        raise ValueError(f"engine must be 'scalar' or 'batch', not {engine!r}")
    jobs = 0 if jobs is None else _integer(jobs, "jobs", 0, 4096)  # 0, as None: every core
    out = _path(out, "the tune directory")
    said = _core.tune(_source(descriptor, "tune descriptor"), out, jobs, bool(resume), bool(force),
                      not progress, engine)
    result = load_tune(out)
    if require_interior and result.at_bound:
        raise TuneAtBound("\n".join(said), result)
    for w in said:
        warnings.warn(w, RuntimeWarning, stacklevel=2)
    return result
