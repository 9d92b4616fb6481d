"""Liénard's hypotheses on ``f`` and ``g``: smoothness, parity, and the sign of ``g``.

This module holds the checks of hypotheses 1-3 of the theorem (textbook Eq. (5.24)):
:func:`hypothesis_smooth` (``f`` and ``g`` continuously differentiable),
:func:`hypothesis_parity` (``g`` odd, ``f`` even) and :func:`hypothesis_g_positive`
(``g(x) > 0`` for ``x > 0``). Each decides with SymPy first and falls back on sampling
(:mod:`oscillators.analysis.lienard.sampling`), saying so in the reason.

Examples
--------
>>> hypothesis_parity(sp.sin(X), "g", odd=True).reason
'g(-x) = -g(x)'
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from sympy.calculus.util import continuous_domain

from oscillators.analysis.lienard.results import Hypothesis
from oscillators.analysis.lienard.sampling import (
    GRID,
    attempt,
    nearest_flagged,
    numeric_versions,
    sampling_note,
)
from oscillators.core.symbols import X

__all__ = ["hypothesis_g_positive", "hypothesis_parity", "hypothesis_smooth"]


def _continuity(expr: sp.Expr, label: str) -> tuple[bool | None, str, str]:
    dom = attempt(lambda: continuous_domain(expr, X, sp.S.Reals))
    if dom is not None:
        if dom == sp.S.Reals:
            return True, "", "symbolic"
        return False, f"{label} = {expr} is not continuous on {sp.S.Reals - dom}", "symbolic"
    # sign, Heaviside, ...: look for a jump where their argument vanishes
    kinks = [a.args[0] for a in expr.atoms(sp.sign, sp.Heaviside, sp.floor, sp.ceiling)]
    for arg in kinks:
        roots = attempt(lambda arg=arg: sp.solveset(arg, X, sp.S.Reals))
        if isinstance(roots, sp.FiniteSet):
            for r in roots:
                if r.free_symbols:
                    continue
                for fn in numeric_versions(expr):
                    h = 1e-7 * (1 + abs(float(r)))
                    lo, hi = fn(np.array([float(r) - h])), fn(np.array([float(r) + h]))
                    if abs(hi[0] - lo[0]) > 1e-6 * (1 + abs(lo[0])):
                        return False, f"{label} = {expr} jumps at x = {r}", "symbolic"
    for fn in numeric_versions(expr):
        y = fn(GRID)
        if not np.all(np.isfinite(y)):
            k = int(np.argmax(~np.isfinite(y)))
            return False, f"{label} = {expr} is not finite at x = {GRID[k]:.6g}", "sampling"
        jumps = np.abs(np.diff(y)) / (1 + np.abs(y[:-1]))
        if np.max(jumps) > 0.5:
            k = int(np.argmax(jumps))
            return False, f"{label} = {expr} seems to jump near x = {GRID[k]:.6g}", "sampling"
    return True, f"{sampling_note(expr)} for {label}", "sampling"


def hypothesis_smooth(f: sp.Expr, g: sp.Expr) -> Hypothesis:
    """Hypothesis 1: ``f`` and ``g`` are continuously differentiable.

    Examples
    --------
    >>> hypothesis_smooth(sp.Abs(X) - 1, X).reason
    "f' = sign(x) jumps at x = 0"
    """
    statement = "f and g are continuously differentiable"
    methods, notes = set(), []
    for label, e in (("f", f), ("f'", sp.diff(f, X)), ("g", g), ("g'", sp.diff(g, X))):
        ok, why, method = _continuity(e, label)
        methods.add(method)
        if ok is False:
            return Hypothesis("smooth", statement, False, why, method)
        if why:
            notes.append(why)
    method = "sampling" if "sampling" in methods else "symbolic"
    reason = "f, f', g, g' are continuous on the reals" + (f" ({notes[0]})" if notes else "")
    return Hypothesis("smooth", statement, True, reason, method)


def hypothesis_parity(expr: sp.Expr, label: str, odd: bool) -> Hypothesis:
    """Hypothesis 2 (``g`` odd, ``odd=True``) or 3 (``f`` even): ``label`` names the function.

    Examples
    --------
    >>> h = hypothesis_parity(1 + X - X**2, "f", odd=False)
    >>> h.name, h.holds, h.method
    ('f_even', False, 'sampling')
    """
    word = "odd" if odd else "even"
    name = f"{label}_{word}"
    statement = f"{label} is {word}"
    mirrored = expr.subs(X, -X)
    diff = attempt(lambda: sp.simplify(mirrored + expr if odd else mirrored - expr))
    if diff == 0:
        return Hypothesis(name, statement, True, f"{label}(-x) = {'-' if odd else ''}{label}(x)",
                          "symbolic")
    test = mirrored + expr if odd else mirrored - expr
    for fn in numeric_versions(test):
        y = np.abs(fn(GRID))
        scale = 1 + np.abs(numeric_versions(expr)[0](GRID))
        with np.errstate(all="ignore"):
            rel = np.where(np.isfinite(y / scale), y / scale, 0.0)
        bad = (rel > 1e-9) | (np.isfinite(scale) & ~np.isfinite(y))
        if np.any(bad):
            near = bad & (np.abs(GRID) <= 5)
            x0 = GRID[int(np.argmax(np.where(near, rel, -1.0)))] if np.any(near) else (
                nearest_flagged(GRID, bad))
            sign = "-" if odd else ""
            return Hypothesis(name, statement, False,
                              f"{label}(-x) != {sign}{label}(x), e.g. at x = {x0:.6g}", "sampling")
    return Hypothesis(name, statement, True, sampling_note(expr), "sampling")


def hypothesis_g_positive(g: sp.Expr) -> Hypothesis:
    """Hypothesis 2, second half: ``g(x) > 0`` for ``x > 0``.

    Examples
    --------
    >>> hypothesis_g_positive(sp.sin(X)).holds
    False
    >>> hypothesis_g_positive(X + X**3).reason
    'solveset: g > 0 on (0, oo)'
    """
    statement = "g(x) > 0 for x > 0"
    half = sp.Interval.open(0, sp.oo)
    pos = attempt(lambda: sp.solveset(g > 0, X, half))
    if isinstance(pos, sp.Set) and not isinstance(pos, sp.ConditionSet):
        if pos == half:
            return Hypothesis("g_positive", statement, True, "solveset: g > 0 on (0, oo)",
                              "symbolic")
        rest = attempt(lambda: half - pos)
        example = attempt(lambda: _point_of(rest))
        where = f" (e.g. x = {example})" if example is not None else f" on {rest}"
        return Hypothesis("g_positive", statement, False, f"g <= 0 somewhere in x > 0{where}",
                          "symbolic")
    xs = GRID[GRID > 0]
    for fn in numeric_versions(g):
        bad = ~(fn(xs) > 0)
        if np.any(bad):
            return Hypothesis("g_positive", statement, False,
                              f"g <= 0 at x = {nearest_flagged(xs, bad):.6g}", "sampling")
    return Hypothesis("g_positive", statement, True, sampling_note(g), "sampling")


def _point_of(s: sp.Set) -> sp.Expr | None:
    """A point of a (non-empty) set of reals."""
    if s is None or s == sp.S.EmptySet:
        return None
    if isinstance(s, sp.FiniteSet):
        return min(s.args, key=lambda v: float(v))
    if isinstance(s, sp.Interval):
        lo, hi = s.inf, s.sup
        if lo.is_finite and hi.is_finite:
            return (lo + hi) / 2
        return lo + 1 if lo.is_finite else (hi - 1 if hi.is_finite else sp.S.Zero)
    if isinstance(s, sp.Union):
        return _point_of(s.args[0])
    return None
