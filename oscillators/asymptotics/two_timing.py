"""The reduced functional of the two-timing step for ``x'' + x = eps*f(x, x')``.

Textbook Sec. 5.4 puts ``x = a(eta) cos(tau) + x_1`` and ``omega = 1 + omega_1``, with the
slow time ``eta = eps*tau``, into the variational equation (5.28)

    delta integral (omega**2 x'**2/2 - x**2/2) dtau + integral eps f delta x dtau = 0,

with ``f`` frozen on the zeroth-order motion, ``f_0 = f(a cos(tau), -a sin(tau))``. Since
``f_0`` does not depend on ``x_1``, its virtual work is the variation of
``integral eps f_0 x_1 dtau``. Counting ``eps``, ``x_1`` and ``omega_1`` as small of first
order (``a_eta = O(1)``), :func:`two_timing_functional`

1. keeps the terms of the integrand that contain ``x_1`` up to second order (the
   quadratic ones and the cross terms with ``a cos(tau)``), the textbook's functional
   before Eq. (5.30);
2. integrates the terms in ``x_1'`` by parts, the derivative of the slow amplitude being
   ``da/dtau = eps*a_eta`` (periodicity removes the boundary terms), and truncates again:
   the integrand of textbook Eq. (5.30).

``x_1`` is varied as a function of ``tau``; its derivative is the whole ``dx_1/dtau``.

Examples
--------
>>> r = two_timing_functional("(1 - x**2)*v")          # van der Pol
>>> sin_part = sp.integrate(r.forcing * sp.sin(r.tau), (r.tau, 0, 2 * sp.pi)) / sp.pi
>>> sp.factor(sp.solve(sin_part, r.a_eta)[0])            # textbook Eq. (5.32)
-a*(a - 2)*(a + 2)/8
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from oscillators.core.formula import to_expression
from oscillators.core.symbols import EPS, TAU, A, V, X

__all__ = ["TwoTimingFunctional", "two_timing_functional"]

A_ETA = sp.Symbol("a_eta", real=True)
OMEGA_1 = sp.Symbol("omega_1", real=True)


@dataclass(frozen=True)
class TwoTimingFunctional:
    """The principal terms in ``x_1`` of the action (5.28), before and after integration by parts.

    Attributes
    ----------
    tau, eps, a, a_eta, omega_1 : sympy.Symbol
        The fast time, the small parameter, the amplitude, its slow derivative
        ``da/deta`` and the frequency correction ``omega_1`` (of order ``eps``).
    x_1 : sympy.Expr
        The unknown correction, the function ``x_1(tau)``.
    f_0 : sympy.Expr
        The frozen force ``f(a cos(tau), -a sin(tau))``: the given ``f`` evaluated there, or
        an undefined function ``f`` of those two arguments.
    functional : sympy.Expr
        The kept terms before integration by parts (textbook Sec. 5.4, before Eq. (5.30)).
    by_parts : sympy.Expr
        The integrand of the reduced functional (textbook Eq. (5.30)).
    forcing : sympy.Expr
        The coefficient of ``x_1`` in ``by_parts``: ``x_1'' + x_1 = forcing`` is its
        Euler-Lagrange equation.

    Examples
    --------
    >>> r = two_timing_functional()
    >>> r.forcing
    2*a*omega_1*cos(tau) + 2*a_eta*epsilon*sin(tau) + epsilon*f(a*cos(tau), -a*sin(tau))
    """

    tau: sp.Symbol
    eps: sp.Symbol
    a: sp.Symbol
    a_eta: sp.Symbol
    omega_1: sp.Symbol
    x_1: sp.Expr
    f_0: sp.Expr
    functional: sp.Expr
    by_parts: sp.Expr
    forcing: sp.Expr


def _truncate(expr: sp.Expr, d: sp.Symbol, order: int) -> sp.Expr:
    expanded = sp.expand(expr)
    return sp.Add(*[t for t in sp.Add.make_args(expanded) if sp.degree(t, d) <= order])


def two_timing_functional(f: Any = None) -> TwoTimingFunctional:
    """Reduce the action (5.28) to the functional (5.30) for the correction ``x_1``.

    Parameters
    ----------
    f : sympy.Expr or str, optional
        The force ``f(x, v)`` of ``x'' + x = eps*f(x, x')`` (``v = x'``), e.g. van der
        Pol's ``"(1 - x**2)*v"``. By default an undefined function ``f(x, v)``, as in
        the textbook.

    Returns
    -------
    TwoTimingFunctional
        The kept terms before and after integration by parts, and the forcing of ``x_1``.

    Raises
    ------
    ValueError
        If ``f`` depends on anything but ``x`` and ``v``.

    Examples
    --------
    >>> r = two_timing_functional()
    >>> r.functional.coeff(r.x_1.diff(r.tau))     # the textbook's three underlined terms
    -2*a*omega_1*sin(tau) - a*sin(tau) + a_eta*epsilon*cos(tau)
    >>> sp.expand(r.by_parts - r.forcing * r.x_1)
    -x_1(tau)**2/2 + Derivative(x_1(tau), tau)**2/2
    """
    d = sp.Dummy("d")                         # order counting: eps, x_1, omega_1 ~ d
    amp = sp.Function("a")(TAU)               # the slow amplitude a(eps*tau)
    amp_eta = sp.Function("a_eta")(TAU)       # da/deta, itself slow
    a_etaeta = sp.Dummy("a_etaeta")
    x_1 = sp.Function("x_1")(TAU)
    if f is None:
        f_of = sp.Function("f")(amp * sp.cos(TAU), -amp * sp.sin(TAU))
    else:
        expr = to_expression(f, {"x": X, "v": V}, "f", functions=True)
        f_of = expr.subs({X: amp * sp.cos(TAU), V: -amp * sp.sin(TAU)}, simultaneous=True)

    def ddtau(expr: sp.Expr) -> sp.Expr:
        """d/dtau with the chain rule of the slow time: a' = eps a_eta, a_eta' = eps a_etaeta."""
        out = sp.diff(expr, TAU)
        return out.subs({sp.Derivative(amp, TAU): d * EPS * amp_eta,
                         sp.Derivative(amp_eta, TAU): d * EPS * a_etaeta})

    x = amp * sp.cos(TAU) + d * x_1
    omega = 1 + d * OMEGA_1
    integrand = (omega**2 * ddtau(x) ** 2 / 2 - x**2 / 2
                 + d * EPS * f_of * (d * x_1))          # virtual work of the frozen force
    functional = _truncate(sp.Add(*[t for t in sp.Add.make_args(sp.expand(integrand))
                                    if t.has(x_1)]), d, 2)

    p, q = sp.Dummy("p"), sp.Dummy("q")
    dx_1 = sp.diff(x_1, TAU)
    poly = sp.Poly(functional.subs(dx_1, p).subs(x_1, q), p, q)
    quadratic = sum((c * p**i * q**j for (i, j), c in poly.terms() if i + j == 2), sp.S.Zero)
    lin_dx = poly.coeff_monomial(p)
    lin_x = poly.coeff_monomial(q)
    by_parts = _truncate(quadratic.subs({p: dx_1, q: x_1}) + (lin_x - ddtau(lin_dx)) * x_1, d, 2)

    frozen = {amp: A, amp_eta: A_ETA}
    functional = sp.expand(functional.subs(d, 1).subs(frozen))
    by_parts = sp.expand(by_parts.subs(d, 1).subs(frozen))
    forcing = sp.expand(by_parts).coeff(x_1)
    return TwoTimingFunctional(
        tau=TAU, eps=EPS, a=A, a_eta=A_ETA, omega_1=OMEGA_1, x_1=x_1,
        f_0=f_of.subs(frozen), functional=functional, by_parts=by_parts, forcing=forcing,
    )
