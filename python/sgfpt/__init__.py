"""sgfpt — adaptive control by fixed point transformations, from Python.

The C++ core runs in process (no executable, no temporary files): a run's series arrive as a
pandas DataFrame with exactly the columns and the doubles of ``series.csv``.

Functions
---------
run(descriptor, *, every=None)            one experiment -> Run (series, summary, experiment)
validate(descriptor)                      the resolved descriptor, or DescriptorError
run_suite(suite, out, *, jobs=None, ...)  a suite into a directory -> its summary DataFrame
run_accuracy(study, out, ...)             an accuracy study into a directory -> Accuracy
tune(descriptor, out, *, jobs=None, ...)  a law's parameters tuned into a directory -> TuneResult
load_run(dir), load_suite(dir), load_accuracy(dir), load_tune(dir)   read what sgfpt wrote
sigmoid(spec), fixed_point(spec)          a sigmoid generator F and its fixed points (Fig. 1)

A descriptor is a dict (the JSON descriptor as Python objects), a path (str or os.PathLike)
or JSON text (a str starting with ``{``). Relative paths inside a file (fuzzy files, a suite's
descriptors) are read from the file's directory; inside a dict or JSON text, from the current
directory. Long work releases the GIL and stops cleanly on Ctrl-C (KeyboardInterrupt), leaving
a suite or a tune resumable with ``resume=True``.

Every file format and descriptor key is documented in the repository's docs/ (docs/python.md
for this module).
"""

import sys as _sys

from . import _sgfpt as _core
from ._errors import DescriptorError, OutputRefused, ReferenceFailed, SgfptError, TuneAtBound, UsageError
from ._run import Run, load_run, run, validate
from ._sigmoid import FixedPoint, Sigmoid, fixed_point, sigmoid
from ._suite import Accuracy, load_accuracy, load_suite, run_accuracy, run_suite
from ._tune import TuneResult, load_tune, tune

__version__ = _core.__version__

# The provenance of what this process writes names the Python program that wrote it.
_core.set_command_line([_sys.executable] + list(_sys.argv))

__all__ = [
    "Accuracy", "DescriptorError", "FixedPoint", "OutputRefused", "ReferenceFailed", "Run",
    "SgfptError", "Sigmoid", "TuneAtBound", "TuneResult", "UsageError", "fixed_point",
    "load_accuracy", "load_run", "load_suite", "load_tune", "run", "run_accuracy", "run_suite",
    "sigmoid", "tune", "validate",
]
