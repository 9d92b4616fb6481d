"""Exact solutions against direct numerical integration and independent special functions."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.special import ellipk

import oscillators as osc

FAST = settings(max_examples=25, deadline=None)


def integrate(accel, y0, t):
    sol = solve_ivp(
        lambda _, y: [y[1], accel(y[0], y[1])],
        (0, t[-1]),
        y0,
        t_eval=t,
        method="DOP853",
        rtol=1e-12,
        atol=1e-13,
    )
    return sol.y


@pytest.mark.parametrize(
    ("eps", "a"), [(0.5, 1.0), (2.0, 1.5), (-0.5, 1.0), (-0.9, 1.0), (-0.2, 2.0), (0.0, 0.7)]
)
def test_duffing_exact_matches_integration(eps: float, a: float) -> None:
    s = osc.duffing_exact(eps, a)
    t = np.linspace(0, 30, 301)
    x, v = integrate(lambda x, v: -x - eps * x**3, [a, 0.0], t)
    np.testing.assert_allclose(s.x(t), x, atol=1e-8)
    np.testing.assert_allclose(s.v(t), v, atol=1e-8)


def test_duffing_constants_textbook_eq_5_13() -> None:
    s = osc.duffing_exact(0.5, 2.0)
    assert s.b == pytest.approx(math.sqrt(3.0)) and s.m == pytest.approx(1 / 3)
    assert s.period == pytest.approx(4 * ellipk(1 / 3) / math.sqrt(3.0), rel=1e-14)
    assert s.omega == pytest.approx(2 * math.pi / s.period)
    soft = osc.duffing_exact(-0.5, 1.0)
    assert soft.m == pytest.approx(-0.5)
    assert soft.period == pytest.approx(4 * ellipk(-0.5) / math.sqrt(0.5), rel=1e-13)


@FAST
@given(eps=st.floats(-0.95, 3.0), a=st.floats(0.0, 2.0), t=st.floats(0.0, 50.0))
@example(eps=1.869140625, a=1.8690433069257522, t=44.03125)  # E = 7.45, off by 1.4e-12
@example(eps=3.0, a=2.0, t=18.75)
@example(eps=3.0, a=2.0, t=50.0)
@example(eps=-0.95, a=0.99, t=50.0)
@example(eps=0.0, a=0.0, t=0.0)
@example(eps=-0.95, a=0.0, t=0.0)
@example(eps=3.0, a=0.0, t=50.0)
@example(eps=-0.95, a=2.0, t=50.0)
@example(eps=0.0, a=2.0, t=50.0)
@example(eps=3.0, a=2.0, t=0.0)
def test_duffing_exact_conserves_energy(eps: float, a: float, t: float) -> None:
    if eps * a * a <= -0.95:
        return
    s = osc.duffing_exact(eps, a)
    x, v = float(s.x(t)), float(s.v(t))
    e = 0.5 * v * v + 0.5 * x * x + 0.25 * eps * x**4
    # relative: the elliptic functions at the argument u = b t (up to about 125 here) carry
    # a rounding error of order |u| machine epsilons, measured up to 2e-13 of the energy
    assert e == pytest.approx(0.5 * a * a + 0.25 * eps * a**4, rel=1e-12, abs=1e-15)
    assert float(s.x(t + s.period)) == pytest.approx(x, abs=1e-9)


@FAST
@given(u=st.floats(-20.0, 20.0), m=st.floats(-30.0, 0.99))
@example(u=-20.0, m=-30.0)
@example(u=20.0, m=0.99)
@example(u=-20.0, m=0.99)
@example(u=20.0, m=-30.0)
def test_elliptic_functions_against_mpmath(u: float, m: float) -> None:
    cn, sn, dn = osc.analysis.cn_sn_dn(u, m)
    for name, ours in (("cn", cn), ("sn", sn), ("dn", dn)):
        ref = complex(mpmath.ellipfun(name, u, m=m))  # mpmath may return an mpc for m < 0
        assert abs(ref.imag) < 1e-12
        assert float(ours) == pytest.approx(ref.real, rel=1e-10, abs=1e-11)


def test_pendulum_exact_matches_integration() -> None:
    t = np.linspace(0, 25, 251)
    for theta0, w0 in [(0.3, 1.0), (2.0, 1.0), (3.0, 1.5)]:
        s = osc.pendulum_exact(theta0, w0)
        x, v = integrate(lambda x, v, w0=w0: -w0 * w0 * np.sin(x), [theta0, 0.0], t)
        np.testing.assert_allclose(s.x(t), x, atol=1e-8)
        np.testing.assert_allclose(s.v(t), v, atol=1e-8)
        assert s.period == pytest.approx(4 * ellipk(math.sin(theta0 / 2) ** 2) / w0, rel=1e-14)
    assert osc.analysis.pendulum_period(0.0) == pytest.approx(2 * math.pi)
    assert osc.pendulum_exact(0.0).x(1.0) == 0.0


@pytest.mark.parametrize("delta", [0.0, 0.3, 0.999, 1.0, 1.001, 2.0, 30.0])
def test_linear_damped_exact_matches_integration(delta: float) -> None:
    t = np.linspace(0, 20, 201)
    s = osc.linear_damped_exact(delta, 1.5, -0.7)
    x, v = integrate(lambda x, v: -x - 2 * delta * v, [1.5, -0.7], t)
    np.testing.assert_allclose(s.x(t), x, atol=1e-9)
    np.testing.assert_allclose(s.v(t), v, atol=1e-9)


def test_linear_damped_textbook_form_and_regimes() -> None:
    delta = 0.2
    s = osc.linear_damped_exact(delta, 2.0)
    nu = math.sqrt(1 - delta**2)
    t = np.linspace(0, 10, 11)
    ref = 2.0 * np.exp(-delta * t) * (np.cos(nu * t) + delta / nu * np.sin(nu * t))
    np.testing.assert_allclose(s.x(t), ref, rtol=1e-13, atol=1e-15)
    kinds = [osc.linear_damped_exact(d).regime for d in (0.0, 0.5, 1.0, 3.0)]
    assert kinds == ["undamped", "underdamped", "critical", "overdamped"]


def test_overdamped_long_times_without_overflow() -> None:
    s = osc.linear_damped_exact(50.0, 1.0, 0.0)
    t = np.array([0.0, 1e-6, 1.0, 1e3, 1e5])
    x = s.x(t)  # RuntimeWarnings are errors in this test suite
    assert np.all(np.isfinite(x)) and x[0] == 1.0 and x[-1] == 0.0
    slow = 50 - math.sqrt(2499)
    assert x[3] == pytest.approx(x[2] * math.exp(-slow * 999), rel=1e-9)


BAD = [
    (osc.duffing_exact, (0.5, -1.0), "a"),
    (osc.duffing_exact, (-1.0, 1.0), "eps"),
    (osc.duffing_exact, (float("nan"), 1.0), "eps"),
    (osc.pendulum_exact, (math.pi,), "theta0"),
    (osc.pendulum_exact, (-0.1,), "theta0"),
    (osc.pendulum_exact, (1.0, 0.0), "omega0"),
    (osc.analysis.pendulum_period, (4.0,), "theta0"),
    (osc.linear_damped_exact, (-0.1,), "delta"),
    (osc.linear_damped_exact, (0.1, float("inf")), "x0"),
    (osc.linear_damped_exact, (0.1, 1.0, float("nan")), "v0"),
    (osc.analysis.cn_sn_dn, (1.0, 1.0), "m"),
]


@pytest.mark.parametrize(("fn", "args", "name"), BAD, ids=[f"{b[0].__name__}-{b[2]}" for b in BAD])
def test_bad_input(fn, args, name) -> None:
    with pytest.raises(ValueError, match=name):
        fn(*args)
