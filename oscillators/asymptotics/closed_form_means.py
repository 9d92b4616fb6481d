"""Exact period means of ``f(a cos s, -a sin s)`` times ``sin s``, ``cos s``: closed forms.

Found by rules, not by a general-purpose integrator, for

* polynomials in ``x`` and ``v`` (exact Fourier averages of ``cos**q * sin**p``);
* a factor ``sin``/``cos`` of a multiple of ``x`` or of ``v`` times such a polynomial, by the
  Jacobi–Anger expansion (``f = sin(v)`` gives ``J1(a)``, textbook Exercise 5.8);
* ``Abs`` and ``sign`` of ``x``, ``v`` (or products of them): the period is split where the
  argument changes sign and each piece is integrated exactly (textbook Exercise 5.10).
"""

from __future__ import annotations

import itertools
from math import comb

import numpy as np
import sympy as sp

from oscillators.core.symbols import TAU, A, V, X

__all__ = ["closed_form_means"]


def _fourier_sin_cos(p: int, q: int) -> dict[int, sp.Expr]:
    """Exponential Fourier coefficients c_n of sin(s)**p * cos(s)**q."""
    counts: dict[int, int] = {}
    for j in range(p + 1):
        for k in range(q + 1):
            n = 2 * j - p + 2 * k - q
            counts[n] = counts.get(n, 0) + comb(p, j) * (-1) ** (p - j) * comb(q, k)
    scale = sp.Integer(1) / (sp.Integer(2) ** (p + q) * sp.I**p)
    return {n: c * scale for n, c in counts.items() if c}


def _bessel_mean(func: type, kind: str, z: sp.Expr, n: int) -> sp.Expr:
    """Mean over a period of func(z*trig(s)) * exp(i*n*s) (Jacobi–Anger)."""
    phase = sp.I ** (-n) if kind == "cos" else sp.Integer(1)
    plus = phase * sp.besselj(-n, z)
    minus = phase * sp.besselj(-n, -z)
    if func is sp.sin:
        return (plus - minus) / (2 * sp.I)
    return (plus + minus) / 2


def _term_mean(term: sp.Expr) -> sp.Expr | None:
    """Period average of one product term, or None if it has no rule."""
    coeff: sp.Expr = sp.Integer(1)
    p = q = 0
    bessel: tuple[type, str, sp.Expr] | None = None
    for factor in sp.Mul.make_args(term):
        if not factor.has(TAU):
            coeff *= factor
            continue
        base, exp = factor.as_base_exp()
        if exp.is_Integer and exp > 0 and base in (sp.sin(TAU), sp.cos(TAU)):
            if base == sp.sin(TAU):
                p += int(exp)
            else:
                q += int(exp)
        elif exp == 1 and bessel is None and isinstance(base, (sp.sin, sp.cos)):
            arg = base.args[0]
            for kind, trig in (("sin", sp.sin(TAU)), ("cos", sp.cos(TAU))):
                z = arg / trig
                if not z.has(TAU):
                    bessel = (type(base), kind, z)
                    break
            else:
                return None
        else:
            return None
    coefficients = _fourier_sin_cos(p, q)
    if bessel is None:
        return coeff * coefficients.get(0, sp.Integer(0))
    func, kind, z = bessel
    total = sum((c * _bessel_mean(func, kind, z, n) for n, c in coefficients.items()), sp.S.Zero)
    return coeff * total


def _piecewise_mean(expr: sp.Expr) -> sp.Expr | None:
    """Average of an integrand with Abs/sign, split where their arguments change sign."""
    atoms = expr.atoms(sp.Abs, sp.sign)
    period = 2 * sp.pi
    breaks: set[sp.Expr] = {sp.Integer(0), period}
    for atom in atoms:
        arg = atom.args[0]
        if arg.free_symbols != {TAU}:
            return None
        zeros = sp.solveset(arg, TAU, sp.Interval(0, period))
        if not isinstance(zeros, sp.FiniteSet):
            return None
        breaks |= set(zeros)
    points = sorted(breaks, key=float)
    total: sp.Expr = sp.S.Zero
    for lo, hi in itertools.pairwise(points):
        mid = (lo + hi) / 2
        rep = {}
        for atom in atoms:
            arg = atom.args[0]
            s = int(np.sign(float(arg.subs(TAU, mid))))
            rep[atom] = s * arg if isinstance(atom, sp.Abs) else sp.Integer(s)
        piece = sp.expand(expr.xreplace(rep))
        if piece.has(sp.Abs, sp.sign):
            return None
        poly = piece.as_poly(sp.sin(TAU), sp.cos(TAU))
        if poly is None or any(c.has(TAU) for c in poly.coeffs()):
            return None
        value = sp.integrate(piece, (TAU, lo, hi))
        if value.has(sp.Integral):
            return None
        total += value
    return total / period


def _closed_mean(expr: sp.Expr) -> sp.Expr | None:
    """(1/2pi) * integral over a period of an expression in tau, or None."""
    expr = sp.expand(expr)
    if expr.has(sp.Abs, sp.sign):
        return _piecewise_mean(expr)
    total: sp.Expr = sp.S.Zero
    for term in sp.Add.make_args(expr):
        mean = _term_mean(term)
        if mean is None:
            return None
        total += mean
    total = sp.expand(total)
    return None if total.has(sp.I) else total


def _tidy(expr: sp.Expr) -> sp.Expr:
    expr = sp.expand(expr)
    if expr.is_polynomial(A):
        return sp.factor_terms(sp.together(expr))
    return expr


def closed_form_means(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr] | None:
    """``(a_eta, omega1)`` of ``f = expr`` in closed form, or None when a rule is missing.

    With ``x = a cos s``, ``v = -a sin s`` (textbook Eq. (5.31))::

        a_eta(a)  = -(1/2pi)   * integral_0^2pi f sin s ds
        omega1(a) = -(1/2pi a) * integral_0^2pi f cos s ds

    Parameters
    ----------
    expr : sympy.Expr
        ``f`` in the symbols ``x``, ``v`` of :mod:`oscillators.core.symbols`.

    Returns
    -------
    (sympy.Expr, sympy.Expr) or None
        Both in the positive amplitude symbol ``a`` of :mod:`oscillators.core.symbols`.

    Examples
    --------
    >>> import sympy as sp
    >>> from oscillators.core.symbols import V, X
    >>> closed_form_means((1 - X**2) * V)              # van der Pol, textbook Eq. (5.32)
    (a*(4 - a**2)/8, 0)
    >>> closed_form_means(-X**3)                       # Duffing: omega = 1 + 3 eps a^2/8
    (0, 3*a**2/8)
    >>> closed_form_means(sp.exp(-X**2) * V) is None   # no rule: left to quadrature
    True
    """
    on_circle = expr.xreplace({X: A * sp.cos(TAU), V: -A * sp.sin(TAU)})
    mean_sin = _closed_mean(on_circle * sp.sin(TAU))
    mean_cos = _closed_mean(on_circle * sp.cos(TAU)) if mean_sin is not None else None
    if mean_sin is None or mean_cos is None:
        return None
    return _tidy(-mean_sin), _tidy(-mean_cos / A)
