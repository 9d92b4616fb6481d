"""Tests of oscillators.asymptotics.variational: the textbook stages, agreement with lindstedt."""

from __future__ import annotations

import pytest
import sympy as sp

from oscillators.asymptotics.lindstedt import lindstedt
from oscillators.asymptotics.variational import action_integrand, variational

TAU, A, EPS = lindstedt("x**3", 1).symbols
W1, W2 = sp.symbols("omega_1 omega_2")
R = sp.Rational


def _same(a: sp.Expr, b: sp.Expr) -> bool:
    return sp.expand(a - b) == 0


@pytest.fixture(scope="module")
def duffing():
    return variational("x**3", order=2)


@pytest.fixture(scope="module")
def square():
    return variational("x**2", order=2)


def test_action_integrand_is_textbook_5_4():
    x = sp.Function("x")(TAU)
    omega = sp.Symbol("omega", positive=True)
    expected = omega**2 * x.diff(TAU) ** 2 / 2 - x**2 / 2 - EPS * x**4 / 4
    assert _same(action_integrand("x**3"), expected)


def test_duffing_first_step_stages(duffing):
    step = duffing.steps[0]
    x0, x1 = sp.Function("x_0")(TAU), sp.Function("x_1")(TAU)
    d0, d1 = x0.diff(TAU), x1.diff(TAU)
    # textbook I_1 before integration by parts
    expected = d1**2 / 2 + d0 * d1 + 2 * W1 * d0 * d1 - x1**2 / 2 - x0 * x1 - EPS * x0**3 * x1
    assert _same(step.functional, expected)
    assert _same(step.trial_x, x0 + x1) and _same(step.trial_omega, 1 + W1)
    # after integration by parts the derivative sits on x_0
    assert not step.by_parts.has(d0 * d1)
    # textbook: the resonant coefficient 2 omega_1 a - (3/4) eps a^3, and (5.7), (5.10)
    assert _same(step.resonant, 2 * W1 * A - R(3, 4) * EPS * A**3)
    assert _same(step.omega, R(3, 8) * EPS * A**2)
    assert _same(step.x, EPS * A**3 / 32 * (sp.cos(3 * TAU) - sp.cos(TAU)))
    forcing = (2 * W1 * A - R(3, 4) * EPS * A**3) * sp.cos(TAU) - EPS * A**3 / 4 * sp.cos(3 * TAU)
    assert _same(step.forcing, forcing)
    assert _same(step.integrand, d1**2 / 2 - x1**2 / 2 + forcing * x1)


def test_duffing_second_step_is_exercise_5_2(duffing):
    step = duffing.steps[1]
    resonant = 2 * W2 * A + W1**2 * A + R(3, 64) * EPS**2 * A**5 - R(1, 16) * W1 * EPS * A**3
    assert _same(step.resonant, resonant)
    assert _same(step.omega, -R(21, 256) * EPS**2 * A**4)


def test_square_steps_are_exercise_5_3(square):
    first, second = square.steps
    assert _same(first.resonant, 2 * W1 * A)
    assert first.omega == 0
    assert _same(first.x, EPS * A**2 / 6 * (-3 + 2 * sp.cos(TAU) + sp.cos(2 * TAU)))
    # with omega_1 = 0 the textbook's resonant term is (2 omega_2 a + 5/6 eps^2 a^3)
    assert _same(second.resonant.subs(W1, 0), 2 * W2 * A + R(5, 6) * EPS**2 * A**3)
    assert _same(second.omega, -R(5, 12) * EPS**2 * A**2)


@pytest.mark.parametrize(("g", "order"), [("x**3", 3), ("x**2", 3), ("x**2 - 2*x**3", 2)])
def test_equals_lindstedt(g, order):
    var = variational(g, order)
    lin = lindstedt(g, order)
    for mine, theirs in zip(var.omega_terms, lin.omega_terms, strict=True):
        assert _same(mine, theirs)
    for mine, theirs in zip(var.x_terms, lin.x_terms, strict=True):
        assert _same(mine, theirs)
    assert _same(var.omega, lin.omega)


@pytest.mark.parametrize("g", ["x**3", "x**2"])
def test_each_correction_solves_its_reduced_problem(g):
    res = variational(g, 2)
    values = {W1: res.omega_terms[1], W2: res.omega_terms[2]}
    for step in res.steps:
        forcing = step.forcing.subs(values)
        # Euler-Lagrange equation of x'^2/2 - x^2/2 + F x:  x'' + x = F (resonance removed)
        residual = sp.expand(step.x.diff(TAU, 2) + step.x - forcing)
        assert _same(residual, 0)
        assert step.x.subs(TAU, 0) == 0
        assert sp.expand(step.x.diff(TAU).subs(TAU, 0)) == 0


@pytest.mark.parametrize("order", [0, 5, 2.0, "2", None])
def test_bad_order(order):
    with pytest.raises(ValueError, match="order"):
        variational("x**3", order)


@pytest.mark.parametrize(
    "g", ["sin(x)", "x + y", sp.Symbol("k") * sp.Symbol("x") ** 3, 3j, "x.real"]
)
def test_bad_g(g):
    with pytest.raises(ValueError):
        variational(g, 1)
    with pytest.raises(ValueError):
        action_integrand(g)
