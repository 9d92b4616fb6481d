"""oscillators.asymptotics against independent references (exact solutions, published values,
closed forms evaluated with math/scipy)."""

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import oscillators as osc
from oscillators.analysis.signal import measured_frequency
from oscillators.asymptotics.cycle_family import cycle_family, vdp_period_series
from oscillators.asymptotics.envelope import envelope_comparison
from oscillators.asymptotics.relaxation import AsymptoticRangeWarning, relaxation, relaxation_system
from oscillators.asymptotics.waveform import relaxation_waveform

X = sp.Symbol("x", real=True)
V = sp.Symbol("v", real=True)


# -- cycle_family -------------------------------------------------------------------------
def test_cycle_family_matches_the_published_van_der_pol_period():
    # T(mu = 1) = 6.6632868593231... (e.g. Andersen & Geer 1982; Strogatz, Ex. 7.5)
    fam = cycle_family(osc.van_der_pol, [1.0])
    assert fam.period[0] == pytest.approx(6.6632868593231, rel=1e-9)
    assert fam.x_min[0] == pytest.approx(-fam.amplitude[0], rel=1e-9)


def test_cycle_family_small_mu_amplitude_is_that_of_averaging():
    # x'' + x + mu (|x| - 1) x' = 0 (textbook Exercise 5.10): a -> 3 pi / 4 as mu -> 0
    fam = cycle_family(lambda m: osc.weakly_nonlinear((1 - sp.Abs(X)) * V, m), [0.01, 0.02])
    assert fam.amplitude == pytest.approx(3 * np.pi / 4, rel=1e-4)
    assert fam.period == pytest.approx(2 * np.pi, rel=1e-4)


def test_cycle_family_asymmetric_cycle_has_its_own_minimum():
    fam = cycle_family(lambda m: relaxation_system("-(1 + x - x**2)", m), [1000.0], guess=2.7)
    assert fam.amplitude[0] == pytest.approx(0.5 + math.sqrt(5), rel=1e-3)
    assert fam.x_min[0] == pytest.approx(0.5 - math.sqrt(5), rel=1e-3)


def test_relative_error():
    fam = cycle_family(osc.van_der_pol, [1.0])
    assert fam.relative_error(fam.period * 1.1)[0] == pytest.approx(0.1)
    assert fam.relative_error(2.0, of="amplitude")[0] == pytest.approx(2 / fam.amplitude[0] - 1)
    with pytest.raises(ValueError, match="of"):
        fam.relative_error(1.0, of="phase")
    with pytest.raises(ValueError, match="estimate"):
        fam.relative_error([1.0, 2.0])


def test_cycle_family_bad_input():
    with pytest.raises(ValueError, match="make_system"):
        cycle_family(3.0, [1.0])
    with pytest.raises(ValueError, match="values"):
        cycle_family(osc.van_der_pol, [])
    with pytest.raises(ValueError, match="values"):
        cycle_family(osc.van_der_pol, [1.0, np.nan])
    with pytest.raises(ValueError, match="rtol"):
        cycle_family(osc.van_der_pol, [1.0], rtol=0.1)
    with pytest.raises(ValueError, match="System"):
        cycle_family(lambda m: "vdp", [1.0])
    with pytest.raises(ValueError, match="mu"):
        cycle_family(osc.van_der_pol, [-1.0])


# -- vdp_period_series ----------------------------------------------------------------------
def test_vdp_period_series_against_a_direct_integration():
    # independent reference: the half period of the cycle through (a, 0) by scipy, with the
    # cycle located by a shooting iteration on the turning point
    mu = 0.2

    def half_period(a):
        def rhs(t, y):
            return [y[1], -y[0] - mu * (y[0] ** 2 - 1) * y[1]]

        def turn(t, y):
            return y[1]

        turn.direction = 1
        sol = solve_ivp(rhs, (0, 10), [a, 0], events=turn, rtol=1e-12, atol=1e-14)
        return sol.t_events[0][0], -sol.y_events[0][0][0]

    a0, a1 = 2.0, 2.01  # secant iteration on P(a) - a for the half-turn map P
    g0 = half_period(a0)[1] - a0
    for _ in range(12):
        g1 = half_period(a1)[1] - a1
        if abs(g1) < 1e-13:
            break
        a0, a1, g0 = a1, a1 - g1 * (a1 - a0) / (g1 - g0), g1
    t_half = half_period(a1)[0]
    assert vdp_period_series(mu) == pytest.approx(2 * t_half, rel=1e-7)
    assert vdp_period_series(mu, order=1) == pytest.approx(2 * np.pi * (1 + mu**2 / 16))
    both = vdp_period_series(np.array([0.0, mu]))
    assert both == pytest.approx([2 * np.pi, 2 * t_half], rel=1e-7)


def test_vdp_period_series_warns_and_refuses():
    with pytest.warns(AsymptoticRangeWarning):
        vdp_period_series(3.0)
    with pytest.raises(ValueError, match="mu"):
        vdp_period_series(-0.1)
    with pytest.raises(ValueError, match="mu"):
        vdp_period_series("x")
    with pytest.raises(ValueError, match="order"):
        vdp_period_series(0.1, order=3)


# -- relaxation_system / relaxation_waveform ----------------------------------------------------
def test_relaxation_system_is_the_lienard_equation():
    s = relaxation_system("x**2 - 1", 7.0)
    x, v = np.array([0.3, -1.5, 2.0]), np.array([1.0, 0.2, -0.7])
    assert s.accel(x, v) == pytest.approx(-x - 7.0 * (x**2 - 1) * v)
    assert s.params == {"mu": 7.0} and s.stiffness == 7.0
    with pytest.raises(ValueError, match="mu"):
        relaxation_system("x**2 - 1", 0.0)
    with pytest.raises(ValueError, match="phi"):
        relaxation_system("x**2 + 1", 1.0)


def test_relaxation_waveform_of_van_der_pol():
    w = relaxation_waveform(relaxation("x**2 - 1"), n=300)
    c = 3 - 2 * math.log(2)
    assert w.period_coefficient == pytest.approx(c)
    assert w.eta[-1] == pytest.approx(c) and w.jump_times == pytest.approx((c / 2, c))
    assert w.x[0] == 2.0 and w.x[-1] == 2.0 and w.x.min() == -2.0
    # on a slow branch dx/deta = x / (1 - x^2) (textbook Sec. 5.4)
    branch = slice(20, 280)
    slope = np.gradient(w.x[:300], w.eta[:300])[branch]
    xs = w.x[branch]
    assert slope == pytest.approx(xs / (1 - xs**2), rel=2e-3)


def test_relaxation_waveform_bad_input():
    with pytest.raises(ValueError, match="result"):
        relaxation_waveform("x**2 - 1")
    with pytest.raises(ValueError, match="n"):
        relaxation_waveform(relaxation("x**2 - 1"), n=1)


# -- envelope_comparison ---------------------------------------------------------------------
def test_envelope_of_linear_damping_is_exact():
    # f = -v, eps = 2 delta: a = a0 exp(-delta t) and the maxima of the exact solution
    # x0 e^{-delta t}(cos nu t + delta/nu sin nu t) lie on it up to O(delta^2)
    delta = 0.02
    c = envelope_comparison("-v", 2 * delta, 1.5, 40.0)
    assert c.envelope == pytest.approx(1.5 * np.exp(-delta * c.t), rel=1e-12)
    exact = osc.linear_damped_exact(delta, 1.5)
    assert c.x == pytest.approx(exact.x(c.t), abs=1e-7)
    assert c.max_deviation < 2 * delta**2


def test_envelope_comparison_bad_input():
    with pytest.raises(ValueError, match="eps"):
        envelope_comparison("-v", 0.0)
    with pytest.raises(ValueError, match="a0"):
        envelope_comparison("-v", 0.1, -1.0)
    with pytest.raises(ValueError, match="t_end"):
        envelope_comparison("-v", 0.1, 1.0, -5.0)
    with pytest.raises(ValueError):
        envelope_comparison("x + y", 0.1, 1.0)


# -- measured_frequency ------------------------------------------------------------------------
@pytest.mark.parametrize("delta", [0.0, 0.05, 0.3])
def test_measured_frequency_of_the_linear_damped_oscillator(delta):
    assert measured_frequency(osc.linear_damped(delta)) == pytest.approx(
        math.sqrt(1 - delta**2), rel=1e-9)


def test_measured_frequency_bad_input():
    with pytest.raises(ValueError, match="system"):
        measured_frequency("vdp")
    with pytest.raises(ValueError, match="cycles"):
        measured_frequency(osc.linear_damped(0.1), cycles=0)
    with pytest.raises(ValueError, match="y0"):
        measured_frequency(osc.linear_damped(0.1), y0=[(1, 0), (2, 0)])
    with pytest.raises(ValueError, match="oscillation"):
        measured_frequency(osc.linear_damped(-1.0), cycles=1)
