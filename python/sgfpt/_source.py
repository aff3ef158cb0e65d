"""How a descriptor given from Python reaches the C++ core: a path, or JSON text."""

import json
import math
import numbers
import os
import stat

from . import _sgfpt as _core
from ._errors import DescriptorError


# Objects and arrays nest at most this deep (the root is level 1), as in files (docs/cli.md,
# "Limits"); the check's recursion is bounded by it, so neither raises RecursionError.
MAX_DEPTH = 64


def _problem(value, pointer="", depth=0, within=None):
    """The first value of ``value`` JSON cannot hold, as (pointer, message), or None: a NaN or
    an infinity, a 65th level of nesting, or a dict or list inside itself."""
    if isinstance(value, float) and not math.isfinite(value):
        return pointer, "expected a finite number (JSON has no NaN or infinity)"
    if not isinstance(value, (dict, list, tuple)):
        return None
    within = set() if within is None else within  # ids of the containers around this one
    if id(value) in within:
        return pointer, "a dict or list that contains itself (a circular reference); JSON cannot represent it"
    if depth == MAX_DEPTH:
        return pointer, f"objects and arrays nested deeper than {MAX_DEPTH} levels; expected at most {MAX_DEPTH}"
    within.add(id(value))
    if isinstance(value, dict):
        items = ((str(k).replace("~", "~0").replace("/", "~1"), v) for k, v in value.items())
    else:
        items = enumerate(value)
    for key, v in items:
        found = _problem(v, f"{pointer}/{key}", depth + 1, within)
        if found is not None:
            return found
    within.discard(id(value))
    return None


def pointer_text(pointer):
    """A JSON pointer as sgfpt's messages write it: the root as "/" (as the CLI does)."""
    return pointer or "/"


def path(obj, what):
    """``obj`` (str or os.PathLike) as a str path; ``what`` names it in the errors."""
    if isinstance(obj, os.PathLike):
        obj = os.fspath(obj)
    if not isinstance(obj, str):
        raise TypeError(f"{what} must be a str or os.PathLike path, not {type(obj).__name__}")
    if "\0" in obj:
        raise ValueError(f"{what} contains a NUL character: {obj!r}")
    return obj


def regular_file(file):
    """``file`` when it is a regular file (a symbolic link followed), else OSError saying what it
    is, as the CLI refuses it: reading a FIFO waits for a writer forever, a device never ends.
    A missing file raises as open() would."""
    mode = os.stat(file).st_mode
    if not stat.S_ISREG(mode):
        kind = ("a directory" if stat.S_ISDIR(mode) else "a FIFO (named pipe)" if stat.S_ISFIFO(mode)
                else "a character device" if stat.S_ISCHR(mode) else "a block device" if stat.S_ISBLK(mode)
                else "a socket" if stat.S_ISSOCK(mode) else "not a regular file")
        raise OSError(f"cannot read '{file}': it is {kind}; expected a regular file")
    return file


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
        bad = _problem(obj)
        if bad is not None:
            pointer, message = pointer_text(bad[0]), bad[1]
            raise DescriptorError(f"{pointer}: {message}", [(pointer, message)])
        try:
            text = json.dumps(obj, allow_nan=False)
        except (TypeError, ValueError) as e:
            message = f"the {what} is not representable as JSON: {e}"
            raise DescriptorError(f"/: {message}", [("/", message)]) from None
        return _core.Source(False, text)
    if isinstance(obj, str) and obj.lstrip().startswith(("{", "[")):  # JSON text
        return _core.Source(False, obj)
    if isinstance(obj, (str, os.PathLike)):
        return _core.Source(True, path(obj, f"the {what}'s path"))
    raise TypeError(f"the {what} must be a dict, a path or JSON text, not {type(obj).__name__}")
