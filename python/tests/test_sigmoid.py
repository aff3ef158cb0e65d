"""sgfpt.sigmoid and sgfpt.fixed_point against the paper's Fig. 1 and closed forms."""

import numpy as np
import pytest
from scipy.optimize import brentq

import sgfpt

FIG1 = {"kind": "tanh_generated", "K": 0.5, "D": 0.6}  # the paper: g = tanh, K = 0.5, D = 0.6


def F_closed(x, K=0.5, D=0.6):  # F(x) = g^-1(g(x) - K) + D with g = tanh (paper, Section 2)
    return np.arctanh(np.tanh(x) - K) + D


def dF_closed(x, K=0.5, D=0.6):
    return (1 - np.tanh(x) ** 2) / (1 - (np.tanh(x) - K) ** 2)


def test_the_generator_is_the_closed_form():
    F = sgfpt.sigmoid(FIG1)
    assert F.kind == "tanh_generated" and F.spec["K"] == 0.5 and F.spec["D"] == 0.6
    x = np.linspace(-0.5, 4.0, 1001)  # inside the domain tanh(x) - K > -1, i.e. x > atanh(-0.5)
    np.testing.assert_allclose(F(x), F_closed(x), rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(F.derivative(x), dF_closed(x), rtol=1e-12)
    assert isinstance(F(1.0), float)
    assert F(np.zeros((3, 4))).shape == (3, 4)


def test_strided_reversed_and_transposed_arrays():
    F = sgfpt.sigmoid(FIG1)
    x = np.linspace(-0.5, 4.0, 24)
    for view in (x[::2], x[::-1], x.reshape(4, 6).T, x.reshape(4, 6)[:, 1::2], x.astype(np.float32)):
        np.testing.assert_array_equal(F(view), F(np.ascontiguousarray(view, dtype=np.float64)))
        np.testing.assert_allclose(F(view), F_closed(np.asarray(view, dtype=np.float64)), rtol=1e-13, atol=1e-15)
        assert F(view).shape == view.shape
    big = np.linspace(0, 1, 200_001)[::-1]
    np.testing.assert_array_equal(F.derivative(big), F.derivative(big.copy()))


def test_the_domain():
    F = sgfpt.sigmoid(FIG1)
    edge = np.arctanh(-0.5)  # tanh(x) - 0.5 = -1
    assert F.in_domain(edge + 1e-3) and not F.in_domain(edge - 1e-3)
    assert np.isnan(F(edge - 1e-3)) and np.isnan(F.derivative(edge - 1e-3))
    assert list(F.in_domain(np.array([edge - 1, edge + 1]))) == [False, True]


def test_fig1_two_fixed_points_one_contractive():
    # "this function has two fixed points, at the first one |dF/dx| > 1 while at the other one
    # |dF/dx| < 1" (paper, Section 2, Fig. 1). The roots by an independent solver:
    G = lambda x: F_closed(x) - x
    edge = np.arctanh(-0.5)
    xs = np.linspace(edge + 1e-9, 5.0, 20001)
    g = G(xs)
    roots = [brentq(G, a, b, xtol=1e-15) for a, b, ga, gb in zip(xs[:-1], xs[1:], g[:-1], g[1:])
             if np.sign(ga) != np.sign(gb)]
    assert len(roots) == 2
    points = sgfpt.sigmoid(FIG1).fixed_points
    assert len(points) == 2
    for p, r in zip(points, roots):
        assert p.x == pytest.approx(r, abs=1e-12)
        assert p.slope == pytest.approx(dF_closed(r), rel=1e-9)
    assert abs(points[0].slope) > 1 and not points[0].contractive
    assert abs(points[1].slope) < 1 and points[1].contractive
    assert sgfpt.fixed_point(FIG1) == points[1]


def test_every_input_form_and_a_whole_descriptor(tmp_path):
    import json
    (tmp_path / "s.json").write_text(json.dumps(FIG1))
    for spec in (FIG1, json.dumps(FIG1), tmp_path / "s.json", str(tmp_path / "s.json")):
        assert sgfpt.fixed_point(spec) == sgfpt.fixed_point(FIG1)
    # The paper's default sigmoid (atanh_tanh, D): its fixed point is contractive.
    p = sgfpt.fixed_point({"kind": "atanh_tanh", "D": 0.3})
    assert p is not None and p.contractive
    assert sgfpt.sigmoid({"kind": "atanh_tanh", "D": 0.3})(p.x) == pytest.approx(p.x, abs=1e-13)
