"""Series of the exact Duffing solution, derived with SymPy (textbook Eqs. (5.11)-(5.13)).

- :func:`cos_power`: a power of cos tau as a sum of harmonics
  (cos^3 tau = 3/4 cos tau + 1/4 cos 3 tau), the step behind every Lindstedt resonance;
- :func:`duffing_cn_ansatz`: the constants ``b`` and ``m`` of ``x = a cn(bt, m)``, found by
  substituting the ansatz into the equation of motion;
- :func:`elliptic_k_series` and :func:`duffing_exact_period_series`: the series (5.11) of
  K(m) and the small-eps expansion of the exact period ``4K(m)/b``, to any order.

Examples
--------
>>> import sympy
>>> tau = sympy.Symbol("tau")
>>> cos_power(3, tau)
3*cos(tau)/4 + cos(3*tau)/4
>>> r = duffing_cn_ansatz()
>>> r.b2, r.m
(a**2*eps + 1, a**2*eps/(2*(a**2*eps + 1)))
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy
from sympy.simplify.fu import TR8

from oscillators.core import validate as val
from oscillators.core.symbols import A_REAL as a
from oscillators.core.symbols import EPS_REAL as eps
from oscillators.core.symbols import M as m_

__all__ = [
    "CnAnsatz",
    "cos_power",
    "duffing_cn_ansatz",
    "duffing_exact_period_series",
    "elliptic_k_series",
]


def cos_power(n: int, tau: sympy.Symbol) -> sympy.Expr:
    """``cos(tau)**n`` rewritten as a sum of ``cos(k*tau)`` (product-to-sum formulas).

    The product-to-sum rewriting is repeated until nothing changes: from ``n = 4`` on one
    pass leaves powers of ``cos(2*tau)`` behind.

    Parameters
    ----------
    n : int
        The power, >= 0.
    tau : sympy.Symbol
        The argument.

    Examples
    --------
    >>> import sympy
    >>> from oscillators.asymptotics import cos_power
    >>> tau = sympy.Symbol("tau")
    >>> cos_power(3, tau)                  # the resonant cos(tau) of Duffing's x0**3
    3*cos(tau)/4 + cos(3*tau)/4
    >>> cos_power(4, tau)
    cos(2*tau)/2 + cos(4*tau)/8 + 3/8
    """
    n = val.integer("n", n, low=0)
    if not isinstance(tau, sympy.Symbol):
        raise ValueError(f"tau must be a SymPy symbol, got {tau!r}")
    expr = sympy.expand(TR8(sympy.cos(tau) ** n))
    while (again := sympy.expand(TR8(expr))) != expr:
        expr = again
    return expr


@dataclass(frozen=True)
class CnAnsatz:
    """Result of :func:`duffing_cn_ansatz` (named fields).

    Attributes
    ----------
    residual : sympy expression
        ``x'' + x + eps x³`` for ``x = a cn(bt, m)``, as a polynomial in ``c = cn(bt)``.
    equations : tuple
        The coefficients of ``cn`` and ``cn³`` in the residual (both must vanish).
    b2, m : sympy expressions
        The solution: ``b² = 1 + εa²`` and ``m = εa²/(2(1 + εa²))`` (textbook Eq. (5.13)).

    Examples
    --------
    >>> import sympy
    >>> from oscillators.asymptotics import duffing_cn_ansatz
    >>> from oscillators.core.symbols import M
    >>> r = duffing_cn_ansatz()
    >>> r.equations                         # the coefficients of cn and cn**3
    (2*a*b**2*m - a*b**2 + a, a**3*eps - 2*a*b**2*m)
    >>> b = sympy.Symbol("b")
    >>> [sympy.simplify(eq.subs({b**2: r.b2, M: r.m})) for eq in r.equations]
    [0, 0]
    """

    residual: sympy.Expr
    equations: tuple[sympy.Expr, sympy.Expr]
    b2: sympy.Expr
    m: sympy.Expr


def duffing_cn_ansatz() -> CnAnsatz:
    """Substitute ``x = a cn(u, m)``, ``u = bt``, into ``x'' + x + εx³ = 0`` and solve for b, m.

    Uses only the identities ``sn² + cn² = 1``, ``dn² = 1 − m sn²``, ``cn' = −sn dn``,
    ``sn' = cn dn`` and ``dn' = −m sn cn`` (so that ``x`` and ``x''`` are polynomials in
    ``cn``).

    Examples
    --------
    >>> from oscillators.asymptotics import duffing_cn_ansatz
    >>> r = duffing_cn_ansatz()
    >>> r.residual
    c**3*(a**3*eps - 2*a*b**2*m) + c*(2*a*b**2*m - a*b**2 + a)
    >>> r.b2, r.m                           # textbook Eq. (5.13)
    (a**2*eps + 1, a**2*eps/(2*(a**2*eps + 1)))
    """
    b, c, s, d = sympy.symbols("b c s d")
    # derivatives with respect to u of (cn, sn, dn), applied to polynomials in c, s, d

    def du(expr: sympy.Expr) -> sympy.Expr:
        return (sympy.diff(expr, c) * (-s * d) + sympy.diff(expr, s) * (c * d)
                + sympy.diff(expr, d) * (-m_ * s * c))

    x = a * c
    xdd = b**2 * du(du(x))
    residual = sympy.expand((xdd + x + eps * x**3).subs(d**2, 1 - m_ * s**2).subs(s**2, 1 - c**2))
    poly = sympy.Poly(residual, c)
    eq1, eq3 = poly.coeff_monomial(c), poly.coeff_monomial(c**3)
    sol = sympy.solve([eq1, eq3], [b**2, m_], dict=True)
    if not sol:
        sol = sympy.solve([eq1.subs(b**2, sympy.Symbol("B")), eq3.subs(b**2, sympy.Symbol("B"))],
                          [sympy.Symbol("B"), m_], dict=True)
        sol = [{b**2: sol[0][sympy.Symbol("B")], m_: sol[0][m_]}]
    b2 = sympy.factor(sol[0][b**2])
    m = sympy.factor(sol[0][m_])
    return CnAnsatz(residual=sympy.collect(residual, c), equations=(eq1, eq3), b2=b2, m=m)


def elliptic_k_series(m: sympy.Expr, order: int) -> sympy.Expr:
    """Textbook Eq. (5.11): ``K(m) = (π/2) Σ_n [(2n−1)!!/(2n)!!]² mⁿ`` up to ``m**order``.

    Examples
    --------
    >>> elliptic_k_series(m_, 2)
    pi*(9*m**2/64 + m/4 + 1)/2
    """
    order = val.integer("order", order, low=0)
    if isinstance(m, (bool, int, float, sympy.Number)):
        # a number: the series converges (and means K(m)) only for |m| < 1
        if not abs(val.finite("m", m)) < 1:
            raise ValueError(f"m must satisfy |m| < 1, where the series of K(m) converges, "
                             f"got m = {m!r}")
    terms = sum((sympy.factorial2(2 * n - 1) / sympy.factorial2(2 * n)) ** 2 * m**n
                for n in range(order + 1))
    return sympy.pi / 2 * terms


def duffing_exact_period_series(order: int) -> sympy.Expr:
    """The exact Duffing period ``4K(m)/b`` expanded in ε up to ``eps**order``.

    With ``b`` and ``m`` from textbook Eq. (5.13). The first two terms are textbook Eq.
    (5.9); the next one is the 57/256 of textbook Exercise 5.2.

    Examples
    --------
    >>> duffing_exact_period_series(1)
    -3*pi*a**2*eps/4 + 2*pi
    """
    order = val.integer("order", order, low=0)
    b2 = 1 + eps * a**2
    m = eps * a**2 / (2 * b2)
    period = 4 * elliptic_k_series(m, order) / sympy.sqrt(b2)
    return sympy.expand(sympy.series(period, eps, 0, order + 1).removeO())
