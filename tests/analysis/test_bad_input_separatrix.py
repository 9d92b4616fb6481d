"""Issue #19: orbits at or next to a separatrix (turning points, periods).

References are independent of :mod:`oscillators.analysis`: the Duffing period integral by
mpmath (tanh-sinh, 30 digits, with ``E - U`` factored so that no cancellation occurs) and
the pendulum period ``4 K(sin^2(a/2))`` by ``scipy.special.ellipk``.
"""

from __future__ import annotations

import math
import warnings

import mpmath as mp
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.special import ellipk

import oscillators as osc
from oscillators.analysis.period import ACCURACY_RTOL, PeriodAccuracyWarning


def duffing_period_reference(eps: float, amplitude: float) -> float:
    """``4 int_0^a dx / sqrt(2 (U(a) - U(x)))`` for ``U = x^2/2 + eps x^4/4``, by mpmath."""
    with mp.workdps(30):
        e, a = mp.mpf(eps), mp.mpf(amplitude)

        def integrand(y: mp.mpf) -> mp.mpf:  # x = a - y; U(a) - U(x) factored exactly
            x = a - y
            return 1 / mp.sqrt(2 * y * (a + x) * (mp.mpf(1) / 2 + e * (a * a + x * x) / 4))

        return float(4 * mp.quad(integrand, [0, a / 2, a]))


def quiet_period(*args, **kwargs) -> float:
    """``osc.period`` with a PeriodAccuracyWarning turned into an error."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", PeriodAccuracyWarning)
        return osc.period(*args, **kwargs)


# -- item 1: the wall before a hump narrower than the sampling ---------------------------------
def test_softening_duffing_turning_point_stays_before_the_hump() -> None:
    s = osc.duffing(-1 / 6)
    energy = float(s.potential(2.449))
    x_m, x_M = osc.turning_points(s, energy)
    assert x_M < math.sqrt(6) and x_m > -math.sqrt(6)
    assert x_M == pytest.approx(2.449, abs=1e-12) and x_m == pytest.approx(-2.449, abs=1e-12)
    curve = osc.phase_curve(s, energy, n=9)
    assert curve.x[-1] == x_M and np.all(np.isfinite(curve.upper))


def test_softening_duffing_period_by_energy_matches_the_reference() -> None:
    s = osc.duffing(-1 / 6)
    t = quiet_period(s, energy=float(s.potential(2.449)))
    assert t == pytest.approx(duffing_period_reference(-1 / 6, 2.449), rel=1e-9)
    assert t == pytest.approx(28.01, abs=0.01)


def test_softening_duffing_period_just_below_the_hump_is_finite() -> None:
    a = math.sqrt(6) * (1 - 1e-7)
    with pytest.warns(PeriodAccuracyWarning, match="separatrix"):
        t = osc.period(osc.duffing(-1 / 6), amplitude=a)
    assert t == pytest.approx(duffing_period_reference(-1 / 6, a), rel=1e-3)


@settings(max_examples=25, deadline=None)
@given(st.floats(2.0, 2.4494))
@example(2.449)
@example(2.4494)
@example(2.0)
def test_softening_duffing_turning_points_lie_inside_the_hump(a: float) -> None:
    s = osc.duffing(-1 / 6)
    x_m, x_M = osc.turning_points(s, float(s.potential(a)))
    assert -math.sqrt(6) < x_m < 0 < x_M < math.sqrt(6)


# -- item 2: release from the saddle's energy ---------------------------------------------------
@pytest.mark.parametrize(("eps", "x0"), [(0.5, 1.0), (0.25, 2.0), (1.0, 0.5), (2.0, 0.25)])
def test_release_on_the_separatrix_is_refused(eps: float, x0: float) -> None:
    with pytest.raises(ValueError, match=r"x0.*separatrix.*infinite"):
        osc.period(osc.quadratic(eps), x0=x0)


def test_separatrix_energy_of_the_quadratic_spring_is_refused() -> None:
    with pytest.raises(ValueError, match="separatrix"):
        osc.turning_points(osc.quadratic(0.5), float(osc.quadratic(0.5).potential(1.0)))


def test_release_just_inside_the_separatrix_is_computed() -> None:
    t = quiet_period(osc.quadratic(0.5), x0=0.99)
    assert math.isfinite(t) and t > 2 * math.pi


# -- item 3: accuracy next to a separatrix ------------------------------------------------------
@pytest.mark.parametrize("f", [2.5e-7, 1e-6])
def test_pendulum_near_the_separatrix_warns(f: float) -> None:
    a = math.pi * (1 - f)
    with pytest.warns(PeriodAccuracyWarning, match="estimated relative error"):
        t = osc.period(osc.pendulum(), amplitude=a)
    assert t == pytest.approx(4 * ellipk(math.sin(a / 2) ** 2), rel=1e-4)


def test_duffing_unresolvably_close_to_the_separatrix_is_refused() -> None:
    with pytest.raises(ValueError, match=r"amplitude.*separatrix.*within rounding"):
        osc.period(osc.duffing(-1.0), amplitude=1 - 7.9e-9)


@settings(max_examples=25, deadline=None)
@given(st.floats(1e-3, 0.99))
@example(1e-3)
@example(0.99)
def test_pendulum_without_warning_meets_the_accuracy(f: float) -> None:
    """Whenever period() does not warn, it is within ACCURACY_RTOL of 4 K(sin^2(a/2))."""
    a = math.pi * (1 - f)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        t = osc.period(osc.pendulum(), amplitude=a)
    if not any(w.category is PeriodAccuracyWarning for w in caught):
        assert t == pytest.approx(4 * ellipk(math.sin(a / 2) ** 2), rel=ACCURACY_RTOL)


@settings(max_examples=30, deadline=None)
@given(st.floats(2.5e-8, 1e-2))
@example(2.5e-7)
@example(1e-5)
@example(2.5e-8)
@example(1e-2)
def test_pendulum_error_never_exceeds_the_silent_threshold(f: float) -> None:
    """Either a PeriodAccuracyWarning (or a ValueError) or an error below ACCURACY_RTOL."""
    a = math.pi * (1 - f)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            t = osc.period(osc.pendulum(), amplitude=a)
        except ValueError as err:
            assert "separatrix" in str(err)
            return
    warned = any(w.category is PeriodAccuracyWarning for w in caught)
    ref = 4 * ellipk(math.sin(a / 2) ** 2)
    assert warned or abs(t / ref - 1) <= ACCURACY_RTOL
