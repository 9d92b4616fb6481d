"""Symbolic derivations, against references computed independently here."""

import mpmath
import pytest
import sympy
from hypothesis import example, given, settings
from hypothesis import strategies as st

import oscillators as osc


def test_cos_cube_identity_of_the_textbook():
    tau = sympy.Symbol("tau")
    assert (
        sympy.simplify(osc.asymptotics.cos_power(3, tau)
                       - (3 * sympy.cos(tau) / 4 + sympy.cos(3 * tau) / 4))
        == 0
    )


@given(st.integers(min_value=0, max_value=9), st.floats(min_value=-3, max_value=3))
@settings(max_examples=25, deadline=None)
@example(0, -3.0)
@example(0, 3.0)
@example(9, -3.0)
@example(9, 3.0)
def test_cos_power_equals_the_power_numerically(n, value):
    tau = sympy.Symbol("tau")
    expr = osc.asymptotics.cos_power(n, tau)
    assert float(expr.subs(tau, value)) == pytest.approx(mpmath.cos(value) ** n, abs=1e-12)


def test_duffing_equation_from_its_lagrangian():
    t, eps = sympy.symbols("t eps")
    x = sympy.Function("x")(t)
    lagrangian = x.diff(t) ** 2 / 2 - x**2 / 2 - eps * x**4 / 4
    eq = osc.asymptotics.euler_lagrange(lagrangian, x, t)
    assert sympy.simplify(eq - (x.diff(t, 2) + x + eps * x**3)) == 0


def test_cn_ansatz_constants_satisfy_duffing_numerically():
    r = osc.asymptotics.duffing_cn_ansatz()
    eps, a = osc.core.symbols.EPS_REAL, osc.core.symbols.A_REAL
    values = {eps: 0.7, a: 1.3}
    b = float(sympy.sqrt(r.b2.subs(values)))
    m = float(r.m.subs(values))
    # residual of x = a cn(bt|m) in Duffing's equation at a few times, by mpmath
    for tt in (0.1, 0.9, 2.3):

        def x(s):
            return 1.3 * mpmath.ellipfun("cn", b * s, m=m)

        resid = mpmath.diff(x, tt, 2) + x(tt) + 0.7 * x(tt) ** 3
        assert abs(resid) < 1e-10


def test_k_series_matches_mpmath():
    m = 0.1
    series = float(osc.asymptotics.elliptic_k_series(sympy.Float(m), 12))
    assert series == pytest.approx(float(mpmath.ellipk(m)), rel=1e-12)


def test_exact_period_series_matches_the_elliptic_period():
    eps, a = 0.01, 1.0
    symbols = osc.core.symbols
    series = float(osc.asymptotics.duffing_exact_period_series(5).subs({symbols.EPS_REAL: eps,
                                                                        symbols.A_REAL: a}))
    b = (1 + eps * a**2) ** 0.5
    m = eps * a**2 / (2 * (1 + eps * a**2))
    assert series == pytest.approx(float(4 * mpmath.ellipk(m) / b), rel=1e-9)


@pytest.mark.parametrize("bad", [-1, 1.5, "2", True])
def test_bad_orders_and_powers(bad):
    with pytest.raises(ValueError):
        osc.asymptotics.cos_power(bad, sympy.Symbol("tau"))
    with pytest.raises(ValueError):
        osc.asymptotics.elliptic_k_series(osc.core.symbols.M, bad)
    with pytest.raises(ValueError):
        osc.asymptotics.duffing_exact_period_series(bad)


def test_bad_symbols():
    with pytest.raises(ValueError):
        osc.asymptotics.cos_power(2, 1.0)
    t = sympy.Symbol("t")
    with pytest.raises(ValueError):
        osc.asymptotics.euler_lagrange(sympy.Symbol("L"), t, t)
    with pytest.raises(ValueError):
        osc.asymptotics.euler_lagrange("x**2", sympy.Function("x")(t), t)
