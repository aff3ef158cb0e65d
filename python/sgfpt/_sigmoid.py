"""Sigmoid generators and their fixed points (docs/model.md §4; the paper's Fig. 1)."""

import collections
import json

import numpy as np

from . import _sgfpt as _core
from ._source import source as _source

FixedPoint = collections.namedtuple("FixedPoint", "x slope contractive")
FixedPoint.__doc__ = """A fixed point x = F(x) of a sigmoid generator: ``x``, F's ``slope`` F'(x)
there, and whether it is ``contractive`` (|F'(x)| < 1: the SGFPT iteration converges near it)."""


def _numbers(x):
    """``x`` as float64 (any shape); TypeError for what is not numbers (str, None, objects)."""
    a = np.asarray(x)
    if a.dtype.kind not in "biuf":
        raise TypeError(f"expected a number or an array of numbers, got {type(x).__name__} of dtype {a.dtype}")
    return a.astype(np.float64, copy=False)


def _result(y, x):
    return float(y) if np.ndim(x) == 0 else y


class Sigmoid:
    """A sigmoid generator F of the SGFPT adaptation (docs/model.md §4), evaluated by the same
    code the controller runs. Call it on a float or a NumPy array of any shape.

    Attributes: ``kind``, ``spec`` (its resolved descriptor object), ``fixed_point`` (the
    contractive fixed point nearest 0, or None), ``fixed_points`` (every one in
    ``scan_range``, sorted), ``scan_range`` (an interval holding every fixed point).
    """

    def __init__(self, core):
        self._core = core
        self.kind = core.kind
        self.spec = json.loads(core.resolved)

    def __repr__(self):
        return f"<sgfpt.Sigmoid {self.kind!r} {self.spec}>"

    def __call__(self, x):
        """F(x), elementwise; NaN where F is undefined (outside its domain)."""
        return _result(self._core.value(_numbers(x)), x)

    def derivative(self, x):
        """dF/dx, elementwise; NaN outside the domain."""
        return _result(self._core.derivative(_numbers(x)), x)

    def in_domain(self, x):
        """Whether F is defined at x, elementwise (bool, or an array of bool)."""
        d = self._core.in_domain(_numbers(x)) != 0.0
        return bool(d) if np.ndim(x) == 0 else d

    @property
    def scan_range(self):
        """(lo, hi): an interval that holds every fixed point of F (its kind's scan range)."""
        return self._core.scan_range

    @property
    def fixed_points(self):
        """Every fixed point x = F(x) in scan_range, sorted by x, as FixedPoint(x, slope,
        contractive): each sign change of F(x) - x refined by bisection."""
        return [FixedPoint(*p) for p in self._core.fixed_points()]

    @property
    def fixed_point(self):
        """The contractive fixed point nearest 0 (where SGFPT converges), or None."""
        p = self._core.contractive_fixed_point()
        return None if p is None else FixedPoint(*p)


def sigmoid(spec):
    """The sigmoid generator described by ``spec``: the object at
    ``/controller/adaptation/sigmoid`` of a descriptor (a dict, a path or JSON text), or a whole
    descriptor, validated by the descriptor's rules (DescriptorError).

    >>> F = sgfpt.sigmoid({"kind": "tanh_generated", "K": 0.5, "D": 0.6})
    >>> F(np.linspace(-2, 2, 5)), F.fixed_points
    """
    return Sigmoid(_core.Sigmoid(_source(spec, "sigmoid")))


def fixed_point(spec):
    """The contractive fixed point (nearest 0) of the sigmoid ``spec`` as a FixedPoint (None only
    for a registered kind whose rules allow none; the built-in kinds' rules require one, so a
    spec without one is a DescriptorError). ``sigmoid(spec).fixed_points`` lists every fixed point (Fig. 1 shows
    both of tanh's: one repelling, one contractive)."""
    return sigmoid(spec).fixed_point
