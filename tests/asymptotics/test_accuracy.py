"""Error growth of Lindstedt–Poincaré approximations, against the exact Duffing solution."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.special import ellipj, ellipk

from oscillators.asymptotics.accuracy import duffing_error_growth


def exact_omega(eps, a):
    b = math.sqrt(1 + eps * a * a)
    m = eps * a * a / (2 * (1 + eps * a * a))
    return 2 * math.pi * b / (4 * ellipk(m)), b, m


@given(st.floats(0.01, 1.0), st.floats(0.2, 1.5))
@settings(max_examples=20, deadline=None)
@example(0.01, 0.2)
@example(0.01, 1.5)
@example(1.0, 0.2)
@example(1.0, 1.5)
def test_first_order_frequency_error_is_the_textbook_omega_minus_the_exact(eps, a):
    g = duffing_error_growth(eps, a, order=1, t_end=10.0, n_points=200)
    omega, _, _ = exact_omega(eps, a)
    assert g.frequency_error == pytest.approx(1 + 3 / 8 * eps * a * a - omega, abs=1e-12)


def test_solutions_agree_with_scipy_and_start_together():
    g = duffing_error_growth(0.5, 1.0, order=1, t_end=20.0, n_points=2001)
    _, b, m = exact_omega(0.5, 1.0)
    assert np.allclose(g.exact, ellipj(b * g.t, m)[1], atol=1e-12)
    assert g.error[0] == pytest.approx(0.0, abs=1e-14)  # x(0) = a for every order


@pytest.mark.parametrize("order", [0, 1, 2])
def test_error_reaches_half_the_amplitude_near_the_drift_time(order):
    g = duffing_error_growth(0.3, 1.0, order=order, t_end=2000.0, n_points=200001)
    assert 0.3 * g.drift_time < g.time_to(0.5) < 1.0 * g.drift_time


def test_drift_time_grows_like_one_over_eps_squared_at_first_order():
    # frequency error of order 1 is omega_2 = -(21/256) eps^2 a^4 + O(eps^3)
    for eps in (0.01, 0.02):
        g = duffing_error_growth(eps, 1.0, order=1, t_end=1.0, n_points=100)
        assert g.frequency_error * 256 / 21 / eps**2 == pytest.approx(1.0, rel=0.05)


def test_bad_input():
    with pytest.raises(ValueError, match="a must"):
        duffing_error_growth(0.5, 0.0)
    with pytest.raises(ValueError, match="eps"):
        duffing_error_growth(float("nan"), 1.0)
    with pytest.raises(ValueError, match="order"):
        duffing_error_growth(0.5, 1.0, order=-1)
    with pytest.raises(ValueError, match="t_end"):
        duffing_error_growth(0.5, 1.0, t_end=-1)
    with pytest.raises(ValueError, match=r"separatrix|eps"):
        duffing_error_growth(-2.0, 1.0)
    g = duffing_error_growth(0.5, 1.0, t_end=10.0, n_points=200)
    with pytest.raises(ValueError, match="threshold"):
        g.time_to(0.0)
    with pytest.raises(ValueError, match="time"):
        g.at(20.0)
