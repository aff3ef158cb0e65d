"""How a descriptor given from Python reaches the C++ core: a path, or JSON text."""

import json
import math
import numbers
import os

from . import _sgfpt as _core
from ._errors import DescriptorError


def _finite(value, pointer=""):
    """The JSON pointer of the first NaN or infinity in ``value``, or None (JSON has neither)."""
    if isinstance(value, float) and not math.isfinite(value):
        return pointer
    if isinstance(value, dict):
        for k, v in value.items():
            p = _finite(v, pointer + "/" + str(k).replace("~", "~0").replace("/", "~1"))
            if p is not None:
                return p
    if isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            p = _finite(v, f"{pointer}/{i}")
            if p is not None:
                return p
    return None


def path(obj, what):
    """``obj`` (str or os.PathLike) as a str path; ``what`` names it in the errors."""
    if isinstance(obj, os.PathLike):
        obj = os.fspath(obj)
    if not isinstance(obj, str):
        raise TypeError(f"{what} must be a str or os.PathLike path, not {type(obj).__name__}")
    if "\0" in obj:
        raise ValueError(f"{what} contains a NUL character: {obj!r}")
    return obj


def integer(value, what, lo, hi):
    """``value`` as an int in [lo, hi] (any integral type, not bool)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{what} must be an int, not {type(value).__name__}")
    value = int(value)
    if not lo <= value <= hi:
        raise ValueError(f"{what} must be in [{lo}, {hi}], got {value}")
    return value


def size(value, what):
    """A byte limit (``max_output=``) as the core takes it, a float (inf: no limit). None: the
    default (1 GiB); an int: bytes (0: no limit); a str: as ``--max-output`` (``"2G"``,
    ``"500M"``, ``"none"``)."""
    if value is None:
        return _core.default_max_output()
    if isinstance(value, str):
        bytes_ = _core.parse_size(value)
        if bytes_ is None:
            raise ValueError(f"{what}: expected {_core.size_syntax()}, got {value!r}")
        return bytes_
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{what} must be None, an int (bytes) or a str such as '2G', not {type(value).__name__}")
    if value < 0:
        raise ValueError(f"{what} must be >= 0 bytes (0: no limit), got {value}")
    return math.inf if value == 0 else float(value)


def source(obj, what):
    """``obj`` (a dict, a path or JSON text) as the core's Source; ``what`` names it."""
    if isinstance(obj, dict):
        bad = _finite(obj)
        if bad is not None:
            raise DescriptorError(f"{bad or '(root)'}: expected a finite number (JSON has no NaN or infinity)",
                                  [(bad, "expected a finite number (JSON has no NaN or infinity)")])
        try:
            text = json.dumps(obj, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise DescriptorError(f"(root): the {what} is not representable as JSON: {e}",
                                  [("", f"the {what} is not representable as JSON: {e}")]) from None
        return _core.Source(False, text)
    if isinstance(obj, str) and obj.lstrip().startswith(("{", "[")):  # JSON text
        return _core.Source(False, obj)
    if isinstance(obj, (str, os.PathLike)):
        return _core.Source(True, path(obj, f"the {what}'s path"))
    raise TypeError(f"the {what} must be a dict, a path or JSON text, not {type(obj).__name__}")
