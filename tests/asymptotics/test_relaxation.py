"""Tests of oscillators.asymptotics.relaxation against exact values and stiff integration."""

from __future__ import annotations

import warnings

import mpmath
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad, solve_ivp

from oscillators.asymptotics.relaxation import AIRY_ALPHA, AsymptoticRangeWarning, relaxation

X = sp.Symbol("x", real=True)


@pytest.fixture(scope="module")
def vdp():
    return relaxation("x**2 - 1")


@pytest.fixture(scope="module")
def ex512():
    return relaxation(-(1 + X - X**2))


def _numerical_period(mu: float, phi, Phi, estimate: float) -> float:
    """Period of x'' + x + mu phi(x) x' = 0 on its cycle, in Lienard coordinates.

    x' = mu (y - Phi(x)), y' = -x/mu, LSODA (it switches to BDF on the stiff stretches)
    with the analytic Jacobian at rtol 1e-10; the period is the time between upward
    crossings of x = 0 after the first (transient) one. For both equations of this file at
    mu = 10 and 1000 (and van der Pol at 100) it agrees with Radau at the same tolerances
    to 4e-9 relative (at mu = 1000 to 5e-10, where the bound checked is 1e-5); Radau at
    rtol 1e-8, the former reference here, is within 2e-11 of Radau at 1e-10. LSODA takes an
    eighth of Radau's time.
    """

    def rhs(t, s):
        return [mu * (s[1] - Phi(s[0])), -s[0] / mu]

    def jac(t, s):
        return [[-mu * phi(s[0]), mu], [-1.0 / mu, 0.0]]

    def upward(t, s):
        return s[0]

    upward.direction = 1
    sol = solve_ivp(
        rhs,
        (0, 4.5 * estimate),
        [2.0, 0.0],
        method="LSODA",
        jac=jac,
        events=upward,
        rtol=1e-10,
        atol=1e-12,
    )
    crossings = sol.t_events[0]
    assert len(crossings) >= 3
    return float(np.mean(np.diff(crossings[1:])))


def test_van_der_pol_slow_fast_structure(vdp):
    assert sp.simplify(vdp.slow_equation - X / (1 - X**2)) == 0
    assert sp.expand(vdp.slow_integral - (sp.log(sp.Abs(X)) - X**2 / 2)) == 0  # textbook
    # it is a first integral of the slow equation: dS/dx * x_eta = 1
    assert sp.simplify((sp.diff(vdp.slow_integral, X) * vdp.slow_equation).subs(X, 3)) == 1
    assert sp.expand(vdp.fast_integral - (X**3 / 3 - X)) == 0
    assert vdp.folds == (-1, 1)
    assert vdp.landings == (2, -2)  # the jump from -1 lands at 2, from 1 at -2
    assert vdp.amplitude == 2.0
    assert sp.simplify(vdp.period_coefficient - (3 - 2 * sp.log(2))) == 0
    for branch in vdp.branches:
        assert sp.simplify(branch.duration - (sp.Rational(3, 2) - sp.log(2))) == 0


def test_airy_alpha_is_first_zero_of_ai():
    assert AIRY_ALPHA == pytest.approx(-float(mpmath.airyaizero(1)), rel=1e-14)
    assert AIRY_ALPHA == pytest.approx(2.338107, abs=5e-7)


def test_van_der_pol_second_term_is_dorodnitsyn(vdp):
    assert vdp.correction_coefficient == pytest.approx(3 * AIRY_ALPHA, rel=1e-14)
    assert vdp.airy_alpha == AIRY_ALPHA


def test_van_der_pol_periods_against_numerical_integration(vdp):
    c = float(vdp.period_coefficient)
    lead_errors, two_errors = [], []
    for mu in (10.0, 100.0, 1000.0):
        measured = _numerical_period(mu, lambda x: x * x - 1, lambda x: x**3 / 3 - x, c * mu)
        lead_errors.append(abs(vdp.period(mu) - measured) / measured)
        two_errors.append(abs(vdp.period(mu, terms=2) - measured) / measured)
    # the leading term is ~15 % short at mu = 10 and improves with mu
    assert 0.14 < lead_errors[0] < 0.17
    assert lead_errors[0] > lead_errors[1] > lead_errors[2]
    # the Airy correction removes most of the error
    for lead, two in zip(lead_errors, two_errors, strict=True):
        assert two < lead / 8
    assert two_errors[2] < 1e-5


def test_exercise_5_12_folds_landings_and_slow_integral(ex512):
    sqrt5 = sp.sqrt(5)
    assert ex512.folds == ((1 - sqrt5) / 2, (1 + sqrt5) / 2)
    low, high = ex512.landing_values
    assert low == pytest.approx(2.736, abs=5e-4)  # printed in the textbook
    assert high == pytest.approx(-1.736, abs=5e-4)
    expected = sp.log(sp.Abs(X)) + X - X**2 / 2
    assert sp.simplify(ex512.slow_integral - expected) == 0
    assert sp.simplify(ex512.slow_equation - X / (1 + X - X**2)) == 0
    fast = -X - X**2 / 2 + X**3 / 3  # textbook: x_tau - x - x^2/2 + x^3/3 = const
    assert sp.expand(ex512.fast_integral - fast) == 0

    # independent value of c: slow time -phi/x dx along both branches by quadrature
    def rate(x):
        return (1 + x - x * x) / x

    c = quad(rate, low, float(ex512.folds[1]))[0] + quad(rate, high, float(ex512.folds[0]))[0]
    assert float(ex512.period_coefficient) == pytest.approx(c, rel=1e-12)


def test_exercise_5_12_periods_against_numerical_integration(ex512):
    c = float(ex512.period_coefficient)
    phi = lambda x: x * x - x - 1  # noqa: E731
    Phi = lambda x: x**3 / 3 - x**2 / 2 - x  # noqa: E731
    at10 = _numerical_period(10.0, phi, Phi, c * 10)
    assert abs(ex512.period(10.0) - at10) / at10 < 0.13
    assert abs(ex512.period(10.0, terms=2) - at10) / at10 < 0.02
    at1000 = _numerical_period(1000.0, phi, Phi, c * 1000)
    assert abs(ex512.period(1000.0, terms=2) - at1000) / at1000 < 1e-5


def test_small_mu_warns_and_large_mu_does_not(vdp):
    with pytest.warns(AsymptoticRangeWarning, match="mu"):
        vdp.period(1.0)
    with pytest.warns(AsymptoticRangeWarning):
        vdp.period(np.array([2.0, 50.0]), terms=2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert vdp.period(10.0) == pytest.approx(10 * (3 - 2 * np.log(2)))
        assert vdp.period(np.array([10.0, 20.0])).shape == (2,)


@pytest.mark.parametrize(
    "phi",
    [
        "x**2 + 1",  # no folds
        "1 - x**2",  # cycle repelling: negative outside
        "(x - 1)**2*(x + 1)",  # double zero
        "x**2 - 4*x + 3",  # zeros do not enclose 0
        "sin(x) - 0.5",
        "x**2 - y",
        sp.sqrt(2) * X**2 - 1,
        "x**2 - 1; import os",
        "(x**2 - 1)*(x**2 - 4)*(x**2 - 9)",  # six folds
        None,
    ],
)
def test_bad_phi(phi):
    with pytest.raises(ValueError):
        relaxation(phi)


@pytest.mark.parametrize(
    ("mu", "terms"), [(-1.0, 1), (0.0, 1), (np.nan, 1), (np.inf, 1), (10.0, 3), (10.0, 0)]
)
def test_bad_period_arguments(vdp, mu, terms):
    with pytest.raises(ValueError):
        vdp.period(mu, terms=terms)
