"""Tests of oscillators.asymptotics.two_timing against the equation of motion and averaging."""

from __future__ import annotations

import pytest
import sympy as sp
from sympy.calculus.euler import euler_equations

from oscillators.asymptotics.averaging import averaging
from oscillators.asymptotics.two_timing import two_timing_functional

FORCES = ["-v", "(1 - x**2)*v", "(1 - v**2/3)*v", "(1 - x**4)*v", "x**3 + v"]


def _first_order_of_equation_of_motion(f: str) -> tuple[sp.Expr, dict]:
    """x_1'' + x_1 from omega^2 x'' + x = eps f with the ansatz put into the equation itself.

    Independent of the functional: the ansatz x = a(tau) cos(tau) + eps X(tau),
    omega = 1 + eps W goes into the differential equation, with a' = eps a_eta and
    a'' = eps**2 a_etaeta, and the order-eps part is solved for X'' + X.
    """
    tau, eps = sp.symbols("tau epsilon_ref")
    a, w, a_eta, a_etaeta = sp.symbols("a W a_eta a_etaeta")
    amp, big_x = sp.Function("a")(tau), sp.Function("X")(tau)
    x_s, v_s = sp.symbols("x v")
    force = sp.sympify(f, locals={"x": x_s, "v": v_s})
    x = amp * sp.cos(tau) + eps * big_x
    frozen = force.subs({x_s: amp * sp.cos(tau), v_s: -amp * sp.sin(tau)}, simultaneous=True)
    residual = (1 + eps * w) ** 2 * x.diff(tau, 2) + x - eps * frozen
    residual = residual.subs(sp.Derivative(amp, (tau, 2)), eps**2 * a_etaeta)
    residual = residual.subs(sp.Derivative(amp, tau), eps * a_eta).subs(amp, a)
    first = sp.expand(residual).coeff(eps, 1)
    rhs = sp.expand(big_x.diff(tau, 2) + big_x - first)      # = X'' + X
    return rhs, {"tau": tau, "a": a, "W": w, "a_eta": a_eta}


@pytest.mark.parametrize("f", FORCES)
def test_euler_lagrange_of_the_functional_is_the_first_order_equation(f):
    r = two_timing_functional(f)
    (el,) = euler_equations(r.by_parts, [r.x_1], [r.tau])
    # x_1'' + x_1 = forcing, from the functional; x_1 = eps X, omega_1 = eps W
    solved = sp.solve(el, r.x_1.diff(r.tau, 2))[0] + r.x_1
    w = sp.Symbol("W")
    from_functional = sp.expand(solved.subs(r.omega_1, r.eps * w) / r.eps)
    reference, s = _first_order_of_equation_of_motion(f)
    reference = reference.subs({s["tau"]: r.tau, s["a"]: r.a, s["W"]: w, s["a_eta"]: r.a_eta})
    assert sp.simplify(from_functional - reference) == 0


@pytest.mark.parametrize("f", FORCES)
def test_removing_the_resonant_terms_gives_the_averaged_equations(f):
    r = two_timing_functional(f)
    tau = r.tau
    sin_part = sp.integrate(r.forcing * sp.sin(tau), (tau, 0, 2 * sp.pi))
    cos_part = sp.integrate(r.forcing * sp.cos(tau), (tau, 0, 2 * sp.pi))
    sol = sp.solve([sin_part, cos_part], [r.a_eta, r.omega_1], dict=True)[0]
    avg = averaging(f)
    assert sp.simplify(sol[r.a_eta] - avg.a_eta.subs(avg.symbol, r.a)) == 0
    # the package's omega1 is per unit eps; the functional's omega_1 includes eps
    assert sp.simplify(sol[r.omega_1] - r.eps * avg.omega1.subs(avg.symbol, r.a)) == 0


def test_generic_force_and_the_kept_terms():
    r = two_timing_functional()
    dx = r.x_1.diff(r.tau)
    assert r.f_0 == sp.Function("f")(r.a * sp.cos(r.tau), -r.a * sp.sin(r.tau))
    # quadratic part: x_1'**2/2 - x_1**2/2, before and after the integration by parts
    for expr in (r.functional, r.by_parts):
        quad = sp.Poly(expr.subs(dx, sp.Symbol("p")).subs(r.x_1, sp.Symbol("q")),
                       sp.Symbol("p"), sp.Symbol("q"))
        assert quad.coeff_monomial(sp.Symbol("p") ** 2) == sp.Rational(1, 2)
        assert quad.coeff_monomial(sp.Symbol("q") ** 2) == -sp.Rational(1, 2)
    # the a*cos(tau)*x_1 term cancels against the by-parts image of -a*sin(tau)*x_1'
    assert not sp.expand(r.by_parts).has(dx * sp.sin(r.tau))
    assert sp.expand(r.forcing).coeff(sp.cos(r.tau)).subs(r.omega_1, 0) == 0


def test_bad_force():
    with pytest.raises(ValueError, match="f"):
        two_timing_functional("x*y")
