"""Bad input to the asymptotic series (issue #19): refused, never a wrong number."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
import sympy
from hypothesis import example, given, settings
from hypothesis import strategies as st

import oscillators as osc
from oscillators.asymptotics.cycle_family import SMALL_MU_LIMIT, vdp_period_series
from oscillators.asymptotics.relaxation import AsymptoticRangeWarning


@pytest.mark.parametrize("mu", [4.5, 10.0, 1e100, 1e200, np.array([0.1, 10.0])])
def test_vdp_period_series_refuses_mu_beyond_its_range(mu):
    with pytest.raises(ValueError, match=r"mu must be <= 4"):
        vdp_period_series(mu)


def test_vdp_period_series_only_warns_where_it_is_inaccurate():
    with pytest.warns(AsymptoticRangeWarning):
        assert vdp_period_series(SMALL_MU_LIMIT) == pytest.approx(
            2 * math.pi * (1 + 1 - 5 * 256 / 3072)
        )


@settings(max_examples=50, deadline=None)
@given(st.floats(min_value=0.0, max_value=SMALL_MU_LIMIT), st.integers(0, 2))
@example(0.0, 2)
@example(SMALL_MU_LIMIT, 2)
@example(0.0, 0)
@example(SMALL_MU_LIMIT, 0)
def test_vdp_period_series_is_positive_and_at_least_2pi_over_its_range(mu, order):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AsymptoticRangeWarning)
        t = vdp_period_series(mu, order)
    assert math.isfinite(t) and t >= 2 * math.pi * (1 - 1e-15)


# -- lindstedt: the work is estimated and bounded up front ---------------------------------
@pytest.mark.parametrize(("g", "order"), [("x**40", 20), ("x**3 + x**5", 20), ("x**3", 25)])
def test_lindstedt_refuses_work_beyond_the_budget(g, order):
    # refused before any expansion (no timed assertion: it failed on a loaded machine)
    from oscillators.asymptotics.lindstedt import lindstedt

    with pytest.raises(ValueError, match=rf"order={order}.*degree \d+.*budget"):
        lindstedt(g, order)


def test_lindstedt_orders_of_the_book_are_within_the_budget():
    from oscillators.asymptotics.lindstedt import (
        MAX_WORK,
        rational_coefficients,
        work_estimate,
    )
    from oscillators.core.symbols import X

    for g, order in [(X**3, 16), (X**2, 16), (X**2 + X**3, 4), (X**3, 12), (2 * X - X**5 / 3, 5)]:
        assert work_estimate(rational_coefficients(g), order) <= MAX_WORK


# -- more of the probe's reproducers ----------------------------------------------------------
@pytest.mark.parametrize("m", [1e300, 1.0, -1.0, True, math.nan])
def test_elliptic_k_series_refuses_numbers_outside_its_convergence(m):
    with pytest.raises(ValueError, match="m"):
        osc.asymptotics.elliptic_k_series(m, 3)


def test_elliptic_k_series_keeps_numbers_inside_and_symbols():
    assert osc.asymptotics.elliptic_k_series(sympy.Rational(1, 6), 2) == 803 * sympy.pi / 1536
    m = sympy.Symbol("m")
    assert osc.asymptotics.elliptic_k_series(m, 1) == sympy.pi / 2 * (1 + m / 4)


def test_envelope_comparison_refuses_a_release_beyond_the_bounded_magnitude():
    with pytest.raises(ValueError, match="a0 must lie in"):
        osc.asymptotics.envelope_comparison("(1 - x**2)*v", 0.1, 1e300, 10.0)


@pytest.mark.parametrize("mu", [1.0, 2 / 3])
def test_exercise_5_10_period_refuses_mu_beyond_the_first_order_frequency(mu):
    f = "(1 - x**2)*v + x**3"
    with pytest.raises(ValueError, match=r"mu = .* is too large"):
        osc.check.exercise_5_10_period(6.0, f=f, mu=mu)
    assert osc.check.exercise_5_10_period(None, f=f, mu=0.01).status == "no answer"


def test_envelope_comparison_released_far_out_uses_a_stiff_solver() -> None:
    from oscillators.asymptotics import envelope

    system = osc.weakly_nonlinear(sympy.sympify("(1 - x**2)*v"), 0.1)
    assert envelope._method(system, 4.0) is None  # the book's releases: solver unchanged
    assert envelope._method(system, 1e3) == "LSODA"  # rate 1e5: DOP853 took minutes
    c = envelope.envelope_comparison("(1 - x**2)*v", 0.1, 1e3)
    assert np.all(np.isfinite(c.peaks)) and c.max_deviation < 1e-6
