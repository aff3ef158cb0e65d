"""Suites and accuracy studies: sgfpt.run_suite, run_accuracy, load_suite, load_accuracy."""

import csv
import json
import os
import warnings

import numpy as np
import pandas as pd

from . import _sgfpt as _core
from ._source import integer as _integer
from ._source import path as _path
from ._source import regular_file as _regular_file
from ._source import size as _size
from ._source import source as _source

# summary.csv's columns that are not numbers (docs/suites.md).
_TEXT = ("run", "block", "status")
_COUNTS = ("sample", "integrator_steps", "rhs_evaluations")
_NA = ["", "nan", "-nan", "NaN"]


def run_suite(suite, out, *, jobs=None, resume=False, force=False, progress=True,
              max_runs=None, work_limit=True, engine="scalar", max_output=None):
    """Runs every experiment of a suite (a list, grid or Monte Carlo) into the directory ``out``,
    as ``sgfpt suite`` does, and returns its summary (load_suite(out)).

    ``suite`` is a dict, a path or JSON text; every run is validated before any is run
    (DescriptorError). ``jobs``: simulations at once (None or 0: every core). ``resume``: complete a
    suite that was stopped in ``out``; ``force``: replace the suite in ``out`` (built beside
    it, swapped in when complete). ``progress``: a line per finished run on the process's
    stderr. ``max_runs`` refuses larger suites (default 1e6). ``engine``: "scalar" (one run at a
    time per thread, the reference) or "batch" (runs of one structure in lockstep, one per SIMD
    lane; the others on the scalar engine), as ``sgfpt suite --engine``. ``max_output``: a run
    whose files are estimated above it is refused (DescriptorError, before anything is
    written), as ``sgfpt suite --max-output``: None, 1 GiB per run; an int, bytes (0: no
    limit); a str, ``"2G"``, ``"500M"``, ``"none"``. With ``progress`` the estimate of the
    whole suite is printed first.

    The GIL is released while the suite runs, so other Python threads go on. Ctrl-C stops it
    after the runs in flight have stopped and raises KeyboardInterrupt; the runs completed
    stay in ``out`` and ``resume=True`` completes the suite. Runs that fail numerically are
    rows with their status (not exceptions). Raises OutputRefused / UsageError for a wrong
    use of ``out`` (nothing written).
    """
    if resume and force:
        raise ValueError("resume and force exclude each other")
    if engine not in ("scalar", "batch"):
        raise ValueError(f"engine must be 'scalar' or 'batch', not {engine!r}")
    jobs = 0 if jobs is None else _integer(jobs, "jobs", 0, 4096)  # 0, as None: every core
    max_runs = _core.default_max_runs() if max_runs is None else \
        _integer(max_runs, "max_runs", 1, _core.max_runs_ceiling())
    out = _path(out, "the suite directory")
    limit = _size(max_output, "max_output")
    _core.run_suite(_source(suite, "suite"), out, jobs, bool(resume), bool(force),
                    not progress, max_runs, bool(work_limit), engine, limit)
    return load_suite(out)


def _numeric(column):
    """A column of values as numbers when every present value is one, else as written (a
    summary.csv without suite.json or block column: an older sgfpt's, or one copied alone)."""
    present = column.dropna()
    converted = pd.to_numeric(present, errors="coerce")
    if converted.notna().all():
        return pd.to_numeric(column, errors="coerce")
    return column


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _varied(path):
    """suite.json's varied pointers: {pointer: (blocks varying it, every value a number, every
    value an integer)}, or None when suite.json cannot be read."""
    file = os.path.join(path, "suite.json")
    if os.path.lexists(file):
        _regular_file(file)  # there but not a file (a FIFO would block): said, not guessed around
    try:
        with open(file, encoding="utf-8") as f:
            suite = json.load(f)
        varied = {}
        for kind in ("grid", "monte_carlo"):
            for block in suite.get(kind, []):
                for pointer, spec in block["parameters"].items():
                    blocks, number, integer = varied.get(pointer, (set(), True, True))
                    blocks.add(block["name"])
                    if kind == "grid":  # the values themselves; a Monte Carlo value is a double
                        number = number and all(_is_number(v) for v in spec)
                        integer = integer and all(isinstance(v, int) and not isinstance(v, bool) for v in spec)
                    else:  # a double; an index parameter's is a whole number
                        integer = integer and "index" in spec
                    varied[pointer] = (blocks, number, integer)
        return varied
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def _pointer_column(cells, varies, number, integer):
    """A varied pointer's column from its cells as written: a run whose block does not vary it
    is missing (NaN); a number column's cells parsed exactly (int64 when every run has a whole
    number, else float: correctly rounded), a text column's kept as written, "", "nan" and "1.5"
    included."""
    if not number:
        return pd.Series([c if v else np.nan for c, v in zip(cells, varies)], dtype=object)
    if integer and all(varies):
        values = [int(c) if c.lstrip("-").isdigit() else int(float(c)) for c in cells]  # "1e+16"
        if all(-2**63 <= x < 2**63 for x in values):
            return pd.Series(values, dtype=np.int64)
    return pd.Series([float(c) if v else np.nan for c, v in zip(cells, varies)], dtype=np.float64)


def load_suite(path):
    """Reads a suite directory's summary.csv as a DataFrame: one row per run, in run order.

    Columns: ``run`` (the run id, str), ``block`` (category), ``sample`` (Int64: the run's index
    in its grid or Monte Carlo block, <NA> for listed experiments), ``status`` (category: ``ok`` or why a run stopped), the varied
    parameters named by their JSON pointers (numbers when every value suite.json gives the
    pointer is a number, else the text as written: a string value exactly, "", "nan" and "1.5"
    included; NaN for a run whose block does not vary it), the per-joint
    metrics ``<metric>_<joint>`` (float64, NaN for a run without metrics), ``integrator_steps``
    and ``rhs_evaluations`` (Int64) and ``wall_time_s``. The doubles are exactly those written.
    """
    path = _path(path, "the suite directory")
    file = _regular_file(os.path.join(path, "summary.csv"))
    with open(file, encoding="utf-8", newline="") as f:
        header = next(csv.reader(f))  # a quoted name stays whole
    varied = _varied(path) if "block" in header else None
    text = {c: str for c in header if c in _TEXT or c.startswith("/")}
    na = {c: _NA for c in header if c not in _TEXT and (varied is None or not c.startswith("/"))}
    frame = pd.read_csv(file, dtype=text, keep_default_na=False, na_values=na,
                        float_precision="round_trip")
    for c in frame.columns:
        if c in ("block", "status"):
            frame[c] = frame[c].astype("category")
        elif c in _COUNTS:
            frame[c] = frame[c].astype("Int64")
        elif c.startswith("/") and varied is not None and c in varied:
            blocks, number, integer = varied[c]
            frame[c] = _pointer_column(list(frame[c]), [b in blocks for b in frame["block"]], number, integer)
        elif c.startswith("/"):
            frame[c] = _numeric(frame[c].replace("", np.nan))
        elif c not in _TEXT:
            frame[c] = frame[c].astype(np.float64)
    frame.attrs["path"] = path
    return frame


class Accuracy:
    """An accuracy study's results (docs/model.md §12), as ``sgfpt accuracy`` writes them.

    Attributes: ``accuracy`` (accuracy.csv: one row per candidate setting and mode, the error
    against the reference and the work), ``orders`` (orders.csv: the fitted order of each
    fixed-step candidate per mode), ``failures`` (failures.csv: the candidate runs that
    failed), ``reference`` (reference.json: the reference and its self-convergence), ``study``
    (study.json: the resolved study), ``path``.
    """

    def __init__(self, path):
        self.path = _path(path, "the accuracy-study directory")
        read = lambda name: pd.read_csv(_regular_file(os.path.join(self.path, name)), float_precision="round_trip",
                                        keep_default_na=False, na_values=_NA)
        self.accuracy = read("accuracy.csv")
        self.orders = read("orders.csv")
        self.failures = read("failures.csv")
        for name in ("reference", "study"):
            with open(_regular_file(os.path.join(self.path, name + ".json")), encoding="utf-8") as f:
                setattr(self, name, json.load(f))

    def __repr__(self):
        return f"<sgfpt.Accuracy {self.study.get('name', '?')!r}: {len(self.accuracy)} rows>"


def load_accuracy(path):
    """Reads an accuracy-study directory (accuracy.csv, orders.csv, failures.csv,
    reference.json, study.json) as an Accuracy."""
    return Accuracy(path)


def run_accuracy(study, out, *, force=False, progress=True, figures=True, timings=True,
                 formats=("png",), gnuplot="", work_limit=True):
    """Runs an accuracy study (candidate integrators against a tight CVODE reference, closed
    and open loop) into the directory ``out``, as ``sgfpt accuracy`` does, and returns its
    Accuracy.

    ``study`` is a dict, a path or JSON text. ``figures``: draw work_precision in ``formats``
    (png, svg, pdf) with gnuplot (a figure that cannot be drawn is a warning). ``timings=False``
    leaves wall times out (``--no-timings``). Warnings about the reference are issued with
    :mod:`warnings`. Ctrl-C stops it (KeyboardInterrupt; nothing is written). Raises
    ReferenceFailed when the reference run fails, DescriptorError for an invalid study.
    """
    if isinstance(formats, str):
        formats = [formats]
    found = _core.run_accuracy(_source(study, "accuracy study"), _path(out, "the study directory"),
                               bool(force), not progress, bool(figures), bool(timings),
                               bool(work_limit), _path(gnuplot, "gnuplot") if gnuplot else "",
                               ",".join(formats))
    for w in found:
        warnings.warn(w, RuntimeWarning, stacklevel=2)
    return load_accuracy(out)
