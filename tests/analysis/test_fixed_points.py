"""Fixed points and their types: textbook Exercise 5.4, van der Pol, conservative centres."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

import oscillators as osc

FAST = settings(max_examples=25, deadline=None)


@FAST
@given(delta=st.floats(0.01, 0.99))
@example(delta=0.01)
@example(delta=0.99)
def test_damped_pendulum_underdamped(delta: float) -> None:
    pts = osc.fixed_points(osc.damped_pendulum(delta), (-7.0, 7.0))
    np.testing.assert_allclose([p.x for p in pts], np.pi * np.arange(-2, 3), atol=1e-12)
    assert [p.kind for p in pts] == ["stable focus", "saddle"] * 2 + ["stable focus"]
    assert all(p.v == 0.0 for p in pts)
    centre = pts[2]
    assert centre.stable
    np.testing.assert_allclose(
        sorted(centre.eigenvalues.imag), [-math.sqrt(1 - delta**2), math.sqrt(1 - delta**2)]
    )


@FAST
@given(delta=st.floats(1.01, 20.0))
@example(delta=1.01)
@example(delta=20.0)
def test_damped_pendulum_overdamped_and_saddle_eigenvalues(delta: float) -> None:
    pts = osc.fixed_points(osc.damped_pendulum(delta), (-1.0, 4.0))
    assert [p.kind for p in pts] == ["stable node", "saddle"]
    saddle = pts[1]
    assert not saddle.stable and saddle.x == pytest.approx(math.pi, abs=1e-12)
    expected = sorted([-delta - math.sqrt(delta**2 + 1), -delta + math.sqrt(delta**2 + 1)])
    np.testing.assert_allclose(sorted(saddle.eigenvalues.real), expected, rtol=1e-12)
    assert np.all(saddle.eigenvalues.imag == 0)
    # eigenvectors are the separatrix directions: J w = lambda w
    for lam, w in zip(saddle.eigenvalues, saddle.eigenvectors.T, strict=True):
        np.testing.assert_allclose(saddle.jacobian @ w, lam * w, atol=1e-12)


def test_van_der_pol_origin() -> None:
    for mu, kind in [(0.5, "unstable focus"), (3.0, "unstable node")]:
        (p,) = osc.fixed_points(osc.van_der_pol(mu), (-3, 3))
        assert p.kind == kind and not p.stable
    (p,) = osc.fixed_points(osc.van_der_pol(0.0), (-3, 3))
    assert p.kind == "centre" and p.stable


def test_conservative_centres_and_saddles() -> None:
    pts = osc.fixed_points(osc.duffing(-0.25), (-5, 5))
    assert [(round(p.x, 12), p.kind) for p in pts] == [(-2, "saddle"), (0, "centre"), (2, "saddle")]
    assert pts[1].stable and pts[1].note == ""
    hoop = osc.fixed_points(osc.rotating_hoop(2.0), (-3.0, 3.0))
    c = math.acos(0.25)  # minima where cos(theta) = 1/omega^2
    np.testing.assert_allclose([p.x for p in hoop], [-c, 0.0, c], atol=1e-12)
    assert [p.kind for p in hoop] == ["centre", "saddle", "centre"]
    below = osc.fixed_points(osc.rotating_hoop(0.5), (-3.0, 3.0))
    assert [p.kind for p in below] == ["centre"]
    (at_bifurcation,) = osc.fixed_points(osc.rotating_hoop(1.0), (-3.0, 3.0))
    assert at_bifurcation.kind == "degenerate" and "zero eigenvalue" in at_bifurcation.note


def test_non_conservative_linear_centre_gets_a_note() -> None:
    s = osc.weakly_nonlinear(lambda x, v: -(v**3), 0.1)  # weak focus, linear centre
    (p,) = osc.fixed_points(s, (-1, 1))
    assert p.kind == "centre" and not p.stable and "non-conservative" in p.note


def test_finite_difference_jacobian_and_double_roots() -> None:
    s = osc.lienard_system(lambda x: 2.0 + 0 * x, lambda x: x - x**3)
    assert s.jac is None
    pts = osc.fixed_points(s, (-2, 2))
    assert [p.kind for p in pts] == ["saddle", "stable node", "saddle"]
    np.testing.assert_allclose(pts[1].jacobian, [[0, 1], [-1, -2]], atol=1e-8)
    double = osc.lienard_system(lambda x: 1.0 + 0 * x, lambda x: x**2)  # tangential root
    (p,) = osc.fixed_points(double, (-1, 1.3))
    assert p.x == pytest.approx(0.0, abs=1e-5) and p.kind == "degenerate"


def test_region_forms_and_endpoints() -> None:
    s = osc.pendulum()
    assert len(osc.fixed_points(s, ((-4, 4), (-1, 1)))) == 3
    assert osc.fixed_points(s, ((-4, 4), (0.5, 1))) == []
    ends = osc.fixed_points(s, (-math.pi, math.pi))
    assert [p.kind for p in ends] == ["saddle", "centre", "saddle"]


def test_classify_trace_determinant_plane() -> None:
    cases = {
        "stable focus": [[0, 1], [-2, -1]],
        "unstable focus": [[0, 1], [-2, 1]],
        "stable node": [[0, 1], [-1, -3]],
        "unstable node": [[0, 1], [-1, 3]],
        "saddle": [[0, 1], [2, -1]],
        "centre": [[0, 1], [-4, 0]],
        "degenerate": [[0, 1], [0, 0]],
    }
    for kind, j in cases.items():
        assert osc.analysis.classify(j) == kind
    assert osc.analysis.classify(np.array([[-1.0, 0.0], [0.0, -1.0]])) == "stable node"


def test_linearise_and_jacobian_at() -> None:
    p = osc.linearise(osc.damped_pendulum(0.5), math.pi)
    np.testing.assert_allclose(p.jacobian, [[0, 1], [1, -1]], atol=1e-15)
    np.testing.assert_allclose(osc.analysis.jacobian_at(osc.van_der_pol(2.0), 1.0, 1.0),
                               [[0, 1], [-5, 0]])


def test_bad_input() -> None:
    s = osc.pendulum()
    with pytest.raises(ValueError, match="region"):
        osc.fixed_points(s, (3.0, 1.0))
    with pytest.raises(ValueError, match="region"):
        osc.fixed_points(s, "everywhere")
    with pytest.raises(ValueError, match="region"):
        osc.fixed_points(s, (1.0, 2.0, 3.0))
    with pytest.raises(ValueError, match="n"):
        osc.fixed_points(s, (-1, 1), n=2)
    with pytest.raises(ValueError, match="system"):
        osc.fixed_points("pendulum")
    with pytest.raises(ValueError, match="jacobian"):
        osc.analysis.classify([[1, 2, 3]])
    with pytest.raises(ValueError, match="tol"):
        osc.analysis.classify([[0, 1], [-1, 0]], tol=0.0)
    with pytest.raises(ValueError, match="x"):
        osc.analysis.jacobian_at(s, float("nan"))
    with pytest.raises(ValueError, match="v"):
        osc.linearise(s, 0.0, float("inf"))
    with pytest.raises(ValueError, match="system"):
        osc.analysis.jacobian_at(None, 0.0)
