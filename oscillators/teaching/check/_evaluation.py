"""Evaluate SymPy expressions safely with mpmath and test identities at random points."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from oscillators.teaching.check._result import Unreadable

__all__ = []

_MAX_EXPONENT = 64  # largest Bessel order evaluated (the formula grammar's exponent limit)

_RNG_POINTS = 6

_IDENTITY_RTOL = 1e-15


def _sample_points(domains: Mapping[sp.Symbol, tuple[float, float]]) -> list[dict]:
    rng = np.random.default_rng(20260508)
    return [
        {s: sp.Float(rng.uniform(lo, hi), 30) for s, (lo, hi) in domains.items()}
        for _ in range(_RNG_POINTS)
    ]


_EXP_LIKE = (sp.exp, sp.sinh, sp.cosh)

_PERIODIC = (sp.sin, sp.cos, sp.tan)

_MPMATH = {sp.sin: mpmath.sin, sp.cos: mpmath.cos, sp.tan: mpmath.tan, sp.exp: mpmath.exp,
           sp.log: mpmath.log, sp.asin: mpmath.asin, sp.acos: mpmath.acos, sp.atan: mpmath.atan,
           sp.sinh: mpmath.sinh, sp.cosh: mpmath.cosh, sp.tanh: mpmath.tanh, sp.Abs: abs}

_LARGEST_EXPONENT = 1e5  # e**(1e5): larger arguments of exp-like functions are refused

_LARGEST_PHASE = 1e30


def _too_large() -> Unreadable:
    return Unreadable("a value in the expression is too large to evaluate")


def _walk(e: sp.Expr, subs: Mapping[sp.Symbol, Any]) -> Any:
    """Evaluate with mpmath node by node, refusing arguments that would explode (an
    ``exp(exp(exp(100)))`` would otherwise never finish)."""
    if e in subs:
        return subs[e]
    if e.is_Number or e.is_NumberSymbol:
        return mpmath.mpmathify(e.evalf(30))
    if isinstance(e, sp.Add):
        return mpmath.fsum([_walk(t, subs) for t in e.args])
    if isinstance(e, sp.Mul):
        out = mpmath.mpf(1)
        for t in e.args:
            out = out * _walk(t, subs)
        return out
    if isinstance(e, sp.Pow):
        base, exponent = _walk(e.base, subs), _walk(e.exp, subs)
        if base == 0:
            if mpmath.re(exponent) <= 0:
                raise ZeroDivisionError("0 to a non-positive power")
            return mpmath.mpf(0)
        if abs(exponent) * (abs(mpmath.log(base)) + 1) > _LARGEST_EXPONENT:
            raise _too_large()
        return mpmath.power(base, exponent)
    if e.func is sp.besselj:
        order, z = (_walk(t, subs) for t in e.args)
        if abs(z) > 1e6 or abs(order) > _MAX_EXPONENT:
            raise _too_large()
        return mpmath.besselj(order, z)
    if e.func in _MPMATH and len(e.args) == 1:
        arg = _walk(e.args[0], subs)
        if e.func in _EXP_LIKE and abs(mpmath.re(arg)) > _LARGEST_EXPONENT:
            raise _too_large()
        if e.func in _PERIODIC and abs(arg) > _LARGEST_PHASE:
            raise _too_large()
        return _MPMATH[e.func](arg)
    # anything else can only come from a SymPy object the student built in Python
    return mpmath.mpmathify(complex(e.evalf(30, subs=dict(subs))))


def evaluate_at(expr: sp.Expr, point: Mapping[sp.Symbol, Any]) -> complex:
    with mpmath.workdps(30):
        return complex(_walk(expr, {s: mpmath.mpf(str(v)) for s, v in point.items()}))


def same_function(
    answer: sp.Expr, reference: sp.Expr, domains: Mapping[sp.Symbol, tuple[float, float]]
) -> bool:
    """Identity test at random points with 30-digit arithmetic (agreement to 1e-15)."""
    for point in _sample_points(domains):
        ref = evaluate_at(reference, point)
        try:
            got = evaluate_at(answer, point)
        except (TypeError, ValueError, OverflowError, ZeroDivisionError):
            return False
        if not (math.isfinite(got.real) and math.isfinite(got.imag)):
            return False
        if abs(got - ref) > _IDENTITY_RTOL * max(1.0, abs(ref)):
            return False
    return True
