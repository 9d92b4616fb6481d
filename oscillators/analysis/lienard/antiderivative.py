"""Liénard's hypothesis on ``F = int_0^x f``: one positive zero ``b``, then growth.

This module holds :func:`antiderivative` (``F``, left as an integral where SymPy cannot
do it) and :func:`antiderivative_hypotheses`, the checks of hypothesis 4 of the theorem
(textbook Eq. (5.24)): ``F`` has exactly one positive zero ``b``, is negative on
``(0, b)``, positive and nondecreasing for ``x > b``, and ``F -> oo``. Each decides with
SymPy first and falls back on sampling (:mod:`oscillators.analysis.lienard.sampling`).

Examples
--------
>>> mu = sp.Symbol("mu", positive=True)
>>> antiderivative(mu * (X**2 - 1))
mu*x**3/3 - mu*x
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from oscillators.analysis.lienard.results import Hypothesis
from oscillators.analysis.lienard.sampling import (
    GRID,
    PARAM_VALUES,
    attempt,
    b_samples,
    numeric_antiderivatives,
    numeric_versions,
    sampling_note,
)
from oscillators.core.symbols import X

__all__ = ["antiderivative", "antiderivative_hypotheses"]

_ONE_ZERO = "F has exactly one positive zero b"
_NEGATIVE_BELOW = "F < 0 on (0, b)"
_INCREASING_ABOVE = "F > 0 and nondecreasing for x > b"
_UNBOUNDED = "F(x) -> oo as x -> oo"


def antiderivative(f: sp.Expr) -> sp.Expr:
    """``F = int_0^x f``, or the unevaluated integral where SymPy cannot do it.

    Examples
    --------
    >>> antiderivative(sp.cos(X))
    sin(x)
    """
    F = attempt(lambda: sp.integrate(f, (X, 0, X)))
    if F is None or F.has(sp.Integral):
        return sp.Integral(f, (sp.Dummy("s"), 0, X)) if F is None else F
    return F


def antiderivative_hypotheses(
    f: sp.Expr, F: sp.Expr
) -> tuple[Hypothesis, Hypothesis, Hypothesis, Hypothesis, sp.Expr | None]:
    """The four parts of hypothesis 4 for ``F = int_0^x f``, and the positive zero ``b``.

    Returns
    -------
    tuple
        ``(F_one_positive_zero, F_negative_below_b, F_increasing_above_b, F_unbounded, b)``
        with ``b`` None unless ``F`` has exactly one positive zero.

    Examples
    --------
    >>> f = X**2 - 1
    >>> *hypotheses, b = antiderivative_hypotheses(f, antiderivative(f))
    >>> [h.holds for h in hypotheses], b
    ([True, True, True, True], sqrt(3))
    """
    if F.has(sp.oo, -sp.oo, sp.zoo, sp.nan):
        why = "F = int_0^x f diverges (f is not integrable at 0)"
        return (Hypothesis("F_one_positive_zero", _ONE_ZERO, False, why, "symbolic"),
                Hypothesis("F_negative_below_b", _NEGATIVE_BELOW, None, why, "n/a"),
                Hypothesis("F_increasing_above_b", _INCREASING_ABOVE, None, why, "n/a"),
                Hypothesis("F_unbounded", _UNBOUNDED, None, why, "n/a"), None)
    zeros, infinite, zmethod = _positive_zeros(f, F)
    b = None
    if infinite:
        h1 = Hypothesis("F_one_positive_zero", _ONE_ZERO, False,
                        "F has infinitely many positive zeros", zmethod)
    elif zeros is None:
        h1 = Hypothesis("F_one_positive_zero", _ONE_ZERO, None,
                        "the zeros depend on the parameters", zmethod)
    elif len(zeros) == 1:
        b = zeros[0]
        h1 = Hypothesis("F_one_positive_zero", _ONE_ZERO, True, f"b = {b}", zmethod.split()[0])
    else:
        shown = ", ".join(f"{float(z):.6g}" for z in zeros[:4]) if zeros else "none"
        where = " in (0, 60]" if zmethod != "symbolic" else ""
        h1 = Hypothesis("F_one_positive_zero", _ONE_ZERO, False,
                        f"F has {len(zeros)} positive zeros{where} ({shown}"
                        f"{', ...' if len(zeros) > 4 else ''})", zmethod)
    if b is None:
        h2 = Hypothesis("F_negative_below_b", _NEGATIVE_BELOW, None, "no unique positive zero b",
                        "n/a")
        h3 = Hypothesis("F_increasing_above_b", _INCREASING_ABOVE, None,
                        "no unique positive zero b", "n/a")
    else:
        h2 = _hypothesis_sign_below(f, F, b)
        h3 = _hypothesis_above(f, F, b)
    h4 = _hypothesis_unbounded(f, F)
    return h1, h2, h3, h4, b


def _positive_zeros(f: sp.Expr, F: sp.Expr) -> tuple[list[sp.Expr] | None, bool, str]:
    """The positive zeros of F: (zeros, infinitely_many, method)."""
    z = None if F.has(sp.Integral) else attempt(
        lambda: sp.solveset(F, X, sp.Interval.open(0, sp.oo)))
    if isinstance(z, sp.FiniteSet):
        return sorted(z.args, key=lambda v: float(v.subs({s: 1 for s in v.free_symbols}))), \
            False, "symbolic"
    if isinstance(z, sp.Set) and z.is_empty:
        return [], False, "symbolic"
    if isinstance(z, sp.Set) and not isinstance(z, sp.ConditionSet) and z.is_finite_set is False:
        return None, True, "symbolic"
    # sampling: sign changes on (0, 60], refined (per trial value of the parameters)
    xs = np.linspace(1e-3, 60.0, 600) if F.has(sp.Integral) else GRID[GRID > 0]
    results = []
    for fn in numeric_antiderivatives(f, F):
        y = fn(xs)
        idx = np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]
        results.append([brentq(lambda s, fn=fn: float(fn(np.array([s]))[0]), xs[i], xs[i + 1])
                        for i in idx])
    if len({len(r) for r in results}) != 1:
        return None, False, "sampling"
    return [sp.Float(v) for v in results[len(results) // 2]], False, "sampling in (0, 60]"


def _sign_at(expr: sp.Expr, point: sp.Expr, fns: list[Callable[[np.ndarray], np.ndarray]]
             ) -> tuple[int | None, str]:
    value = None if expr.has(sp.Integral) else attempt(lambda: sp.simplify(expr.subs(X, point)))
    if value is not None:
        if value.is_positive:
            return 1, "symbolic"
        if value.is_negative:
            return -1, "symbolic"
        if value.is_zero:
            return 0, "symbolic"
    pts = [float(point.subs({s: v for s in point.free_symbols}))
           for v in (PARAM_VALUES if point.free_symbols else (1.0,))]
    signs = {int(np.sign(fn(np.array([p]))[0])) for fn, p in zip(fns, pts * len(fns), strict=False)}
    return (signs.pop() if len(signs) == 1 else None), "sampling"


def _hypothesis_sign_below(f: sp.Expr, F: sp.Expr, b: sp.Expr) -> Hypothesis:
    # F has no zero in (0, b): its sign there is the sign at b/2
    s, method = _sign_at(F, b / 2, numeric_antiderivatives(f, F))
    if s == -1:
        return Hypothesis("F_negative_below_b", _NEGATIVE_BELOW, True,
                          "F(b/2) < 0, no zero in (0, b)", method)
    if s is None:
        return Hypothesis("F_negative_below_b", _NEGATIVE_BELOW, None,
                          "sign of F(b/2) undecided", method)
    return Hypothesis("F_negative_below_b", _NEGATIVE_BELOW, False, "F(b/2) >= 0", method)


def _hypothesis_above(f: sp.Expr, F: sp.Expr, b: sp.Expr) -> Hypothesis:
    statement = _INCREASING_ABOVE
    s, method = _sign_at(F, b + 1, numeric_antiderivatives(f, F))
    if s != 1:
        why = "F(b + 1) <= 0" if s is not None else "sign of F(b + 1) undecided"
        return Hypothesis("F_increasing_above_b", statement, False if s is not None else None,
                          why, method)
    neg = attempt(lambda: sp.solveset(f < 0, X, sp.Interval.open(b, sp.oo)))
    if isinstance(neg, sp.Set) and not isinstance(neg, sp.ConditionSet):
        if neg.is_empty:
            return Hypothesis("F_increasing_above_b", statement, True,
                              "F(b + 1) > 0 and f = F' >= 0 on (b, oo)", "symbolic")
        return Hypothesis("F_increasing_above_b", statement, False,
                          f"F decreases where f < 0: {neg}", "symbolic")
    for fn, bv in zip(numeric_versions(f), b_samples(b), strict=False):
        xs = GRID[GRID > bv]
        bad = fn(xs) < -1e-12
        if np.any(bad):
            return Hypothesis("F_increasing_above_b", statement, False,
                              f"f < 0 at x = {xs[int(np.argmax(bad))]:.6g} > b", "sampling")
    return Hypothesis("F_increasing_above_b", statement, True, sampling_note(f), "sampling")


def _hypothesis_unbounded(f: sp.Expr, F: sp.Expr) -> Hypothesis:
    statement = _UNBOUNDED
    lim = None if F.has(sp.Integral) else attempt(lambda: sp.limit(F, X, sp.oo))
    if lim is not None and lim != sp.nan:
        if lim == sp.oo:
            return Hypothesis("F_unbounded", statement, True, "limit(F, x, oo) = oo", "symbolic")
        return Hypothesis("F_unbounded", statement, False, f"limit(F, x, oo) = {lim}", "symbolic")
    xs = np.array([1e1, 1e2, 1e3, 1e4])
    for fn in numeric_antiderivatives(f, F):
        y = fn(xs)
        if not (np.all(np.diff(y) > 0) and y[-1] > 10 * abs(y[0]) + 1):
            return Hypothesis("F_unbounded", statement, False,
                              f"F at x = 10, ..., 1e4: {np.array2string(y, precision=3)}",
                              "sampling")
    return Hypothesis("F_unbounded", statement, True,
                      "sympy could not decide; F grows steadily at x = 10 ... 1e4 (sampled)",
                      "sampling")
