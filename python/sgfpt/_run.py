"""One experiment: sgfpt.run, sgfpt.validate, sgfpt.load_run and their Run."""

import json
import os

import numpy as np
import pandas as pd

from . import _sgfpt as _core
from ._source import integer as _integer
from ._source import path as _path
from ._source import regular_file as _regular_file
from ._source import size as _size
from ._source import source as _source


class Run:
    """The results of one experiment, as ``sgfpt run`` writes them into a directory.

    Attributes
    ----------
    series : pandas.DataFrame
        series.csv: exactly its columns (``t`` first, then the plant's and the law's columns,
        docs/model.md §10) and the same doubles, bit for bit, one row per output cycle (the
        same for ``/output/format`` ``"npy"``; no rows for ``"none"``).
    summary : dict
        summary.json: ``status`` (``"ok"`` or why the run stopped), ``t_end``, the metrics, the
        final state, the provenance.
    experiment : dict
        experiment.json: the resolved descriptor, every default filled in; running it again
        gives the same run.
    """

    def __init__(self, series, summary, experiment, *, _texts=None, _inputs=()):
        self._header = [str(c) for c in series.columns]  # series.csv's, as produced
        self.series = series
        self.summary = summary
        self.experiment = experiment
        self._texts = _texts  # (summary.json, experiment.json) as the core wrote them
        self._inputs = list(_inputs)

    def __repr__(self):
        return (f"<sgfpt.Run {self.experiment.get('name', '?')!r}: {self.summary.get('status')}, "
                f"{len(self.series)} rows x {len(self.series.columns)} columns>")

    def to_dir(self, path, force=False, *, max_output=None):
        """Writes the series, summary.json and experiment.json into the directory ``path`` as
        ``sgfpt run --out path`` would: built beside it under a temporary name and renamed, so
        ``path`` holds the old run or the new one, whole. The series is written in the run's
        ``/output/format``: series.csv, series.npy with series.json, or no file for ``"none"``.

        ``path`` must not exist, unless ``force`` is true and it is a run directory sgfpt
        wrote, holding nothing sgfpt did not write (its manifest says what it wrote) and none
        of the run's input files (anything else raises OutputRefused, listing what is in the
        way, and nothing is written). Returns ``path``.

        ``max_output`` bounds the files' size, estimated from the rows as they are (series.csv
        at 25 bytes a number at most): above it, OutputRefused and nothing is written. None:
        1 GiB; an int: bytes, 0 for no limit; a str as ``sgfpt run --max-output``: ``"2G"``,
        ``"500M"``, ``"none"``.

        The run is written as it was produced: ``series``' values as they are now (its columns
        must still be series.csv's, in order), summary.json and experiment.json as the core
        wrote them (edits of the ``summary`` and ``experiment`` dicts are not written).
        """
        columns = [str(c) for c in self.series.columns]
        if columns != self._header:
            raise ValueError(f"the series' columns are no longer series.csv's: {columns} != {self._header}")
        summary, experiment = self._texts or (json.dumps(self.summary, indent=2) + "\n",
                                              json.dumps(self.experiment, indent=2) + "\n")
        values = np.ascontiguousarray(self.series.to_numpy(dtype=np.float64))
        limit = _size(max_output, "max_output")
        _core.write_run(_path(path, "the run directory"), bool(force), columns,
                        values, summary, experiment, self._inputs, limit)
        return path


def validate(descriptor, *, work_limit=True):
    """Validates an experiment descriptor and returns it resolved (a dict with every default
    filled in: what experiment.json holds).

    ``descriptor`` is a dict, a path or JSON text. Raises DescriptorError, whose ``errors``
    list every problem as ``(pointer, message)`` (``"/"`` for the document itself, as the CLI
    writes it); nothing is run. ``work_limit=False`` lifts the bound on a run's work
    (``--no-work-limit``). The GIL is released while it reads; Ctrl-C stops it.
    """
    return json.loads(_core.validate(_source(descriptor, "descriptor"), bool(work_limit)))


def run(descriptor, *, every=None, work_limit=True, max_output=None):
    """Runs one experiment in process and returns its Run (series, summary, experiment).

    ``descriptor`` is a dict, a path or JSON text (see the package's help). ``every``, when
    given, replaces the descriptor's ``/output/every`` (a series row every this many control
    cycles). The GIL is released while the descriptor is read and the simulation runs; Ctrl-C
    stops it at the next control cycle and raises KeyboardInterrupt (in every thread with a
    call in flight; a call started afterwards runs). A run that fails numerically is not an
    exception: its ``summary["status"]`` says why (``"diverged"``, …) and the series ends there.

    Raises DescriptorError for an invalid descriptor (nothing is run), and for a run whose
    files (what ``to_dir`` writes, as ``sgfpt run`` would) are estimated above ``max_output``:
    None, 1 GiB; an int, bytes (0: no limit); a str as ``--max-output`` (``"2G"``, ``"none"``).
    The series held in memory is at most 8 bytes a number of that estimate's rows.

    >>> r = sgfpt.run("experiments/paper/fully_soft_adaptive.json")
    >>> r.summary["status"], r.series["q1"].iloc[-1]
    """
    if every is not None:
        every = _integer(every, "every", -(2**62), 2**62)  # its range: the descriptor's rules
    header, values, summary, experiment, inputs = _core.run(
        _source(descriptor, "descriptor"), every, bool(work_limit), _size(max_output, "max_output"))
    series = pd.DataFrame(values, columns=header, copy=False)
    return Run(series, json.loads(summary), json.loads(experiment), _texts=(summary, experiment),
               _inputs=inputs)


def _read_text(path):
    with open(_regular_file(path), encoding="utf-8") as f:
        return f.read()


def _read_npy_series(path):
    """series.npy by numpy.load, its columns from the sidecar series.json (docs/model.md §10)."""
    sidecar = json.loads(_read_text(os.path.join(path, "series.json")))
    columns = [str(c) for c in sidecar["columns"]]
    values = np.load(_regular_file(os.path.join(path, sidecar["file"])), allow_pickle=False)
    if values.dtype != np.float64 or values.ndim != 2 or values.shape != (sidecar["rows"], len(columns)):
        raise ValueError(f"{os.path.join(path, sidecar['file'])}: a {values.dtype} array of shape "
                         f"{values.shape}, series.json says {sidecar['rows']} rows of {len(columns)} float64")
    return pd.DataFrame(values, columns=columns, copy=False)


def load_run(path):
    """Reads a run directory that ``sgfpt run`` (or a suite) wrote: its Run, with the series'
    doubles exactly as written (series.csv's shortest round-trip text parsed exactly, or
    series.npy's doubles, by the run's ``/output/format``). A run of format ``"none"`` has an
    empty series (no rows, no columns: none were recorded)."""
    path = _path(path, "the run directory")
    summary, experiment = (_read_text(os.path.join(path, f)) for f in ("summary.json", "experiment.json"))
    resolved = json.loads(experiment)
    output = resolved.get("output") if isinstance(resolved, dict) else None
    form = output.get("format", "csv") if isinstance(output, dict) else "csv"  # older runs: csv
    if form == "csv":
        series = pd.read_csv(_regular_file(os.path.join(path, "series.csv")), float_precision="round_trip",
                             dtype=np.float64)
    elif form == "npy":
        series = _read_npy_series(path)
    elif form == "none":
        series = pd.DataFrame(dtype=np.float64)
    else:
        raise ValueError(f"{os.path.join(path, 'experiment.json')}: unknown /output/format {form!r}")
    return Run(series, json.loads(summary), resolved, _texts=(summary, experiment))
