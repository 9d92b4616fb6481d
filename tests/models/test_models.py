"""The model factories: vectorised accelerations, analytic Jacobians, energies, errors."""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import numpy as np
import pytest
import sympy as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st

import oscillators as osc

X, V = sp.symbols("x v")
FAST = settings(max_examples=25, deadline=None)
coord = st.floats(-2.0, 2.0)


#: One instance of every factory (both sympy and callable forms where they exist), by the
#: call that makes it. They are made when a test first asks for one (:func:`model`), not
#: when the file is collected: each pytest worker collects every file, and the symbolic
#: Jacobian of ``point_on_curve`` takes a second to simplify.
MODELS: dict[str, Callable[[], osc.System]] = {
    "harmonic()": lambda: osc.harmonic(),
    "duffing(0.7)": lambda: osc.duffing(0.7),
    "duffing(-0.3)": lambda: osc.duffing(-0.3),
    "quadratic(0.1)": lambda: osc.quadratic(0.1),
    "pendulum(1.3)": lambda: osc.pendulum(1.3),
    "damped_pendulum(0.2)": lambda: osc.damped_pendulum(0.2),
    "rotating_hoop(2.0)": lambda: osc.rotating_hoop(2.0),
    "point_on_curve(cosh(x) - 1)": lambda: osc.point_on_curve(sp.cosh(X) - 1),
    "linear_damped(0.4)": lambda: osc.linear_damped(0.4),
    "turbulent(0.5)": lambda: osc.turbulent(0.5),
    "turbulent(0.5, 1 - cos(x))": lambda: osc.turbulent(0.5, 1 - sp.cos(X)),
    "van_der_pol(3.0)": lambda: osc.van_der_pol(3.0),
    "rayleigh(0.5)": lambda: osc.rayleigh(0.5),
    "lienard_system(x**2 - 1, x + x**3)": lambda: osc.lienard_system(X**2 - 1, X + X**3),
    "weakly_nonlinear((1 - x**4)*v, 0.1)": lambda: osc.weakly_nonlinear((1 - X**4) * V, 0.1),
}


@cache
def model(call: str) -> osc.System:
    """The system made by ``call``, a key of :data:`MODELS`, :data:`CONSERVATIVE` or
    :data:`ODD` (the same call is the same system in each), made once."""
    return {**MODELS, **CONSERVATIVE, **ODD}[call]()


@pytest.mark.parametrize("call", MODELS)
def test_accel_is_vectorised(call: str) -> None:
    system = model(call)
    x = np.linspace(-1, 1, 12).reshape(3, 4)
    v = np.linspace(-0.5, 0.7, 12).reshape(3, 4)
    a = system.accel(x, v)
    assert a.shape == (3, 4)
    singles = [float(system.accel(xi, vi)) for xi, vi in zip(x.ravel(), v.ravel(), strict=True)]
    np.testing.assert_allclose(a.ravel(), singles, rtol=1e-14)
    if system.jac is not None:
        dfdx, dfdv = system.jac(x, v)
        assert np.shape(dfdx) == (3, 4) and np.shape(dfdv) == (3, 4)


@pytest.mark.parametrize("call", MODELS)
def test_jacobian_matches_finite_differences(call: str) -> None:
    system = model(call)
    assert system.jac is not None
    x, v, h = np.array([-0.8, 0.3, 1.1]), np.array([0.4, -0.9, 0.2]), 1e-6
    dfdx, dfdv = system.jac(x, v)
    fd_x = (system.accel(x + h, v) - system.accel(x - h, v)) / (2 * h)
    fd_v = (system.accel(x, v + h) - system.accel(x, v - h)) / (2 * h)
    np.testing.assert_allclose(dfdx, fd_x, atol=1e-7)
    np.testing.assert_allclose(dfdv, fd_v, atol=1e-7)


CONSERVATIVE: dict[str, Callable[[], osc.System]] = {
    **{call: MODELS[call] for call in ("harmonic()", "duffing(0.7)", "duffing(-0.3)",
                                       "quadratic(0.1)", "pendulum(1.3)", "rotating_hoop(2.0)",
                                       "point_on_curve(cosh(x) - 1)")},
    "point_on_curve(x**4/4 - x**2/2, g=9.81)":
        lambda: osc.point_on_curve(X**4 / 4 - X**2 / 2, g=9.81),
}


@pytest.mark.parametrize("call", CONSERVATIVE)
@FAST
@given(x=coord, v=coord)
@example(x=-2.0, v=-2.0)
@example(x=2.0, v=2.0)
@example(x=-2.0, v=2.0)
@example(x=2.0, v=-2.0)
def test_energy_is_a_first_integral(call: str, x: float, v: float) -> None:
    system = model(call)
    # dE/dt = E_x * v + E_v * accel must vanish (finite-difference gradient of E)
    h = 1e-6
    ex = (system.energy(x + h, v) - system.energy(x - h, v)) / (2 * h)
    ev = (system.energy(x, v + h) - system.energy(x, v - h)) / (2 * h)
    rate = ex * v + ev * system.accel(x, v)
    assert system.conservative
    assert abs(rate) < 1e-6 * (1 + abs(ex * v))


@FAST
@given(x=coord, v=coord, mu=st.floats(0.0, 5.0))
@example(x=-2.0, v=-2.0, mu=0.0)
@example(x=2.0, v=2.0, mu=5.0)
@example(x=-2.0, v=2.0, mu=5.0)
@example(x=2.0, v=-2.0, mu=0.0)
def test_van_der_pol_energy_balance(x: float, v: float, mu: float) -> None:
    # textbook Eq. (5.22): d/dt (x'^2 + x^2)/2 = mu (1 - x^2) x'^2
    s = osc.van_der_pol(mu)
    rate = x * v + v * s.accel(x, v)
    assert rate == pytest.approx(mu * (1 - x * x) * v * v, abs=1e-12)


@FAST
@given(x=coord, v=coord, delta=st.floats(0.0, 3.0))
@example(x=-2.0, v=-2.0, delta=0.0)
@example(x=2.0, v=2.0, delta=3.0)
@example(x=-2.0, v=2.0, delta=3.0)
@example(x=2.0, v=-2.0, delta=0.0)
def test_damped_pendulum_dissipation(x: float, v: float, delta: float) -> None:
    s = osc.damped_pendulum(delta)
    rate = np.sin(x) * v + v * s.accel(x, v)
    assert rate == pytest.approx(-2 * delta * v * v, abs=1e-12)


ODD: dict[str, Callable[[], osc.System]] = {
    "duffing(0.5)": lambda: osc.duffing(0.5),
    "duffing(-0.2)": lambda: osc.duffing(-0.2),
    "pendulum()": lambda: osc.pendulum(),
    "damped_pendulum(0.3)": lambda: osc.damped_pendulum(0.3),
    "van_der_pol(2.0)": lambda: osc.van_der_pol(2.0),
    "rayleigh(0.4)": lambda: osc.rayleigh(0.4),
    "rotating_hoop(1.5)": lambda: osc.rotating_hoop(1.5),
    "turbulent(0.7)": lambda: osc.turbulent(0.7),
}


@pytest.mark.parametrize("call", ODD)
@FAST
@given(x=coord, v=coord)
@example(x=-2.0, v=-2.0)
@example(x=2.0, v=2.0)
@example(x=-2.0, v=2.0)
@example(x=2.0, v=-2.0)
def test_odd_systems_are_symmetric(call: str, x: float, v: float) -> None:
    system = model(call)
    assert system.accel(-x, -v) == pytest.approx(-system.accel(x, v), abs=1e-14)


def test_textbook_forms() -> None:
    x, v = 0.7, -0.4
    assert osc.duffing(0.3).accel(x, v) == pytest.approx(-x - 0.3 * x**3)
    assert osc.quadratic(0.1).accel(x, v) == pytest.approx(-x - 0.1 * x**2)
    assert osc.pendulum(2.0).accel(x, v) == pytest.approx(-4 * np.sin(x))
    assert osc.damped_pendulum(0.2).accel(x, v) == pytest.approx(-0.4 * v - np.sin(x))
    hoop = osc.rotating_hoop(2.0)
    assert hoop.accel(x, v) == pytest.approx(4 * np.sin(x) * np.cos(x) - np.sin(x))
    assert hoop.potential(x) == pytest.approx(-np.cos(x) + np.cos(2 * x))
    assert osc.linear_damped(0.1).accel(x, v) == pytest.approx(-0.2 * v - x)
    assert osc.turbulent(0.5).accel(x, v) == pytest.approx(-0.5 * abs(v) * v - x)
    assert osc.van_der_pol(2.0).accel(x, v) == pytest.approx(-x - 2 * (x * x - 1) * v)
    assert osc.rayleigh(0.1).accel(x, v) == pytest.approx(-x + 0.1 * (1 - v * v / 3) * v)
    assert osc.pendulum().angle and osc.damped_pendulum(0.1).angle and hoop.angle
    assert osc.van_der_pol(100.0).stiffness == 100.0 and osc.van_der_pol(0.1).stiffness == 1.0


def test_pendulum_cubic_truncation_is_duffing() -> None:
    # textbook Example 5.2: sin(phi) ~ phi - phi^3/6 gives Duffing with alpha = -1/6
    phi = 1e-2
    assert osc.pendulum().accel(phi, 0.0) == pytest.approx(
        osc.duffing(-1 / 6).accel(phi, 0.0), rel=1e-9
    )


def test_point_on_curve_matches_lagrange_equation() -> None:
    # Euler-Lagrange equation of L = (1 + y'^2) x'^2 / 2 - g y derived independently here
    t = sp.Symbol("t")
    q = sp.Function("q")(t)
    g = 2.0
    y = sp.sin(q) + q**2 / 3
    lag = (1 + sp.diff(y, q) ** 2) * sp.diff(q, t) ** 2 / 2 - g * y
    el = sp.diff(sp.diff(lag, sp.diff(q, t)), t) - sp.diff(lag, q)
    qdd = sp.solve(el, sp.diff(q, t, 2))[0]
    ref = sp.lambdify((X, V), qdd.subs(sp.diff(q, t), V).subs(q, X))
    s = osc.point_on_curve(sp.sin(X) + X**2 / 3, g=g)
    for x, v in [(0.3, 0.5), (-1.2, 2.0), (2.0, -0.7)]:
        assert s.accel(x, v) == pytest.approx(ref(x, v), rel=1e-12)
    assert s.energy(0.3, 0.5) == pytest.approx(
        0.5 * (1 + (np.cos(0.3) + 0.2) ** 2) * 0.25 + g * (np.sin(0.3) + 0.03)
    )


def test_point_on_curve_callable_equals_sympy() -> None:
    a = osc.point_on_curve(X**2 / 2)
    b = osc.point_on_curve(lambda x: x**2 / 2, dy=lambda x: x, d2y=lambda x: 1.0 + 0 * x)
    x, v = np.linspace(-2, 2, 7), np.linspace(1, -1, 7)
    np.testing.assert_allclose(a.accel(x, v), b.accel(x, v), rtol=1e-14)
    np.testing.assert_allclose(a.energy(x, v), b.energy(x, v), rtol=1e-14)
    assert b.jac is None and a.y_expr == X**2 / 2


def test_lienard_and_weakly_nonlinear_reproduce_van_der_pol() -> None:
    mu = 0.8
    vdp = osc.van_der_pol(mu)
    lie = osc.lienard_system(mu * (X**2 - 1), X)
    wn = osc.weakly_nonlinear((1 - X**2) * V, mu)
    wn_call = osc.weakly_nonlinear(lambda x, v: (1 - x**2) * v, mu)
    x, v = np.linspace(-2, 2, 9), np.linspace(-1, 3, 9)
    for s in (lie, wn, wn_call):
        np.testing.assert_allclose(s.accel(x, v), vdp.accel(x, v), rtol=1e-13, atol=1e-15)
    assert wn.f_expr == (1 - X**2) * V and wn_call.f_expr is None
    np.testing.assert_allclose(wn.f(x, v), (1 - x**2) * v)
    np.testing.assert_allclose(wn_call.f(x, v), (1 - x**2) * v)
    assert isinstance(wn, osc.models.WeaklyNonlinear) and wn.params["eps"] == mu
    assert lie.potential(2.0) == pytest.approx(2.0)


def test_rayleigh_is_weakly_nonlinear_form() -> None:
    eps = 0.3
    wn = osc.weakly_nonlinear(V - V**3 / 3, eps)
    x, v = np.linspace(-2, 2, 9), np.linspace(-1, 3, 9)
    np.testing.assert_allclose(wn.accel(x, v), osc.rayleigh(eps).accel(x, v), rtol=1e-13)


def test_weakly_nonlinear_constant_and_one_symbol() -> None:
    s = osc.weakly_nonlinear(sp.Integer(2), 0.5)
    assert s.accel(np.zeros(3), np.zeros(3)).tolist() == [1.0, 1.0, 1.0]
    t = osc.weakly_nonlinear(sp.sin(V), 0.1)  # textbook Exercise 5.8
    assert t.jac(0.0, 0.0)[1] == pytest.approx(0.1)


def test_zero_parameters_are_accepted() -> None:
    for s in (osc.van_der_pol(0.0), osc.rayleigh(0.0), osc.duffing(0.0), osc.turbulent(0.0)):
        assert s.conservative
        assert s.accel(0.5, 0.3) == pytest.approx(-0.5)


def test_equations_are_latex() -> None:
    # generated from the model's one symbolic definition (SymPy's LaTeX printer)
    assert osc.duffing(-0.2).equation == r"\ddot x - 0.2 x^{3} + x = 0"
    assert osc.damped_pendulum(0.1).equation.startswith(r"\ddot \varphi + 0.2 \dot \varphi")
    assert r"\dot x" in osc.weakly_nonlinear(sp.sin(V), 0.1).equation


BAD = [
    (osc.duffing, (float("nan"),), "eps"),
    (osc.quadratic, (float("inf"),), "eps"),
    (osc.pendulum, (0.0,), "omega0"),
    (osc.damped_pendulum, (-0.1,), "delta"),
    (osc.rotating_hoop, (-1.0,), "omega"),
    (osc.point_on_curve, ("x**2",), "y"),
    (osc.point_on_curve, (X * V,), "y"),
    (osc.point_on_curve, (X**2, 0.0), "g"),
    (osc.point_on_curve, (np.cos,), "dy"),
    (osc.linear_damped, (float("nan"),), "delta"),
    (osc.turbulent, (-1.0,), "c"),
    (osc.turbulent, (0.1, lambda x: x**2), "force"),
    (osc.turbulent, (0.1, "x**2"), "potential"),
    (osc.van_der_pol, (-1.0,), "mu"),
    (osc.van_der_pol, ("big",), "mu"),
    (osc.rayleigh, (-0.5,), "eps"),
    (osc.lienard_system, ("x", X), "f"),
    (osc.lienard_system, (X, X * V), "g"),
    (lambda f, g: osc.lienard_system(f, g, stiffness=0.5), (X, X), "stiffness"),
    (osc.weakly_nonlinear, (X * sp.Symbol("z"), 0.1), "f"),
    (osc.weakly_nonlinear, ("v", 0.1), "f"),
    (osc.weakly_nonlinear, (sp.Eq(X, 1), 0.1), "f"),
    (osc.lienard_system, (True, X), "f"),
    (osc.turbulent, (0.1, X * V), "potential"),
    (osc.weakly_nonlinear, (V, float("nan")), "eps"),
]


@pytest.mark.parametrize(("factory", "args", "name"), BAD, ids=[b[2] for b in BAD])
def test_bad_parameters_raise(factory, args, name) -> None:
    with pytest.raises(ValueError, match=name):
        factory(*args)


def test_lienard_system_with_abs_and_a_plain_symbol():
    # |x| in f (textbook Exercise 5.10); a plain Symbol("x") must work as well as a real one
    x = sp.Symbol("x")
    s = osc.lienard_system(0.5 * (sp.Abs(x) - 1), x)
    assert float(s.accel(-2.0, 1.0)) == pytest.approx(-0.5 * (2 - 1) * 1.0 + 2.0)
    dfdx, dfdv = s.jac(-2.0, 1.0)
    assert float(dfdx) == pytest.approx(-0.5 * (-1.0) * 1.0 - 1.0)
    assert float(dfdv) == pytest.approx(-0.5)


def test_weakly_nonlinear_with_abs_and_plain_symbols():
    # textbook Exercise 5.10 as x'' + x = mu (1 - |x|) x'
    x, v = sp.symbols("x v")
    s = osc.weakly_nonlinear((1 - sp.Abs(x)) * v, 0.5)
    assert float(s.accel(-2.0, 1.0)) == pytest.approx(2.0 + 0.5 * (1 - 2.0) * 1.0)
    dfdx, dfdv = s.jac(-2.0, 1.0)
    assert float(dfdx) == pytest.approx(-1.0 + 0.5 * 1.0)  # d|x|/dx = -1 at x = -2
    assert float(dfdv) == pytest.approx(0.5 * (1 - 2.0))
    assert s.f_expr.free_symbols == {x, v}  # the caller's symbols are kept


def test_numbers_as_forces_stay_sympy_numbers():
    s = osc.lienard_system(0.5, 2)
    assert s.equation == r"\ddot x + \left(0.5\right)\dot x + 2 = 0"
    assert float(s.accel(1.0, 1.0)) == pytest.approx(-2.5)
    assert osc.weakly_nonlinear(0.25, 0.1).f_expr == sp.Float(0.25)
