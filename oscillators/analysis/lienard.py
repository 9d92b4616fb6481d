"""Liénard's theorem, hypothesis by hypothesis, for ``x'' + f(x) x' + g(x) = 0``.

The theorem (textbook Section 5.3, Eq. (5.24)) guarantees exactly one limit cycle, and a
stable one, when

1. ``f`` and ``g`` are continuously differentiable;
2. ``g`` is odd and ``g(x) > 0`` for ``x > 0``;
3. ``f`` is even;
4. ``F(x) = int_0^x f`` has exactly one positive zero ``b``, is negative on ``(0, b)``,
   positive and nondecreasing for ``x > b``, and ``F(x) -> oo`` as ``x -> oo``.

:func:`lienard_conditions` decides each hypothesis with SymPy (``solveset`` over the reals,
``limit``, ``continuous_domain``) and, where SymPy cannot decide, falls back to dense
sampling and says so in the reason. Symbols other than ``x`` are parameters, assumed
positive (or substituted with ``params``). Text input is read by the shared whitelist
grammar of :mod:`oscillators.core.formula` (numbers, ``x``, parameter names, ``+ - * / ** ^``,
and named functions): it is never evaluated, nor handed to ``sympify``.

Examples
--------
>>> res = lienard_conditions("mu*(x^2 - 1)", "x")
>>> res.holds, res.b, res.F
(True, sqrt(3), mu*x**3/3 - mu*x)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
import sympy as sp
from scipy.integrate import quad
from scipy.optimize import brentq
from sympy.calculus.util import continuous_domain

from oscillators.core.formula import Grammar, parse
from oscillators.core.symbols import X

__all__ = ["Hypothesis", "LienardConditions", "lienard_conditions", "parse_expression"]



#: parameters in typed expressions (``mu``, ``eps``, ...) are positive symbols
_GRAMMAR_NEW_NAME = partial(sp.Symbol, positive=True)


# -- typed expressions -----------------------------------------------------------------------
def parse_expression(text: str, variable: str = "x") -> sp.Expr:
    """Parse a formula typed by a user into a SymPy expression, without evaluating code.

    The text is read by the shared whitelist grammar (:mod:`oscillators.core.formula`):
    decimal numbers (kept exact: ``0.1`` is ``1/10``), the variable, parameter names
    (letters, digits, ``_``; they become positive symbols), ``pi``, ``E``, the operators
    ``+ - * / ** ^`` and parentheses, and calls of the grammar's functions (``sin``,
    ``exp``, ``sqrt``, ``abs``, ``sign``, ...). Everything else (attributes, indexing,
    strings, keywords, other functions, implicit products like ``2x``) is rejected.

    Examples
    --------
    >>> parse_expression("0.5*(x^2 - 1)")
    x**2/2 - 1/2
    >>> parse_expression("__import__('os')")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    oscillators.core.formula.FormulaError: calling __import__() is not allowed (...)
    """
    if not isinstance(text, str):
        raise ValueError(f"expression must be a string, got {type(text).__name__}")
    grammar = Grammar(names={variable: sp.Symbol(variable, real=True)},
                      new_name=_GRAMMAR_NEW_NAME)
    return parse(text, grammar)


def _to_expr(obj: Any, name: str, params: Mapping[str, float]) -> sp.Expr:
    if isinstance(obj, str):
        expr = parse_expression(obj)
    elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
        if not math.isfinite(obj):
            raise ValueError(f"{name} must be finite, got {obj!r}")
        expr = sp.nsimplify(obj)
    elif isinstance(obj, sp.Basic):
        expr = obj
    else:
        raise ValueError(f"{name} must be a sympy expression in x or a string, got {obj!r}")
    if not isinstance(expr, sp.Expr):
        raise ValueError(f"{name} must be an expression, got {expr!r}")
    reps: dict[sp.Symbol, sp.Expr] = {}
    for s in expr.free_symbols:
        if s.name == "x":
            reps[s] = X
        elif s.name in params:
            reps[s] = sp.nsimplify(params[s.name])
        else:
            reps[s] = sp.Symbol(s.name, positive=True)
    return expr.xreplace(reps) if reps else expr


# -- results -----------------------------------------------------------------------------------
@dataclass
class Hypothesis:
    """One hypothesis of Liénard's theorem.

    Attributes
    ----------
    name, statement : str
        Short name and the statement checked.
    holds : bool or None
        True / False, or None when it could not be decided (or does not apply).
    reason : str
        Why (a counterexample, the zero found, or how it was sampled).
    method : str
        ``"symbolic"``, ``"sampling"`` or ``"n/a"``.
    """

    name: str
    statement: str
    holds: bool | None
    reason: str
    method: str


@dataclass
class LienardConditions:
    """The hypotheses of Liénard's theorem for ``x'' + f(x) x' + g(x) = 0``.

    Attributes
    ----------
    f, g, F : sympy expressions
        The damping coefficient, the restoring force and ``F = int_0^x f``.
    smooth, g_odd, g_positive, f_even : Hypothesis
        ``f, g`` continuously differentiable; ``g`` odd; ``g > 0`` for ``x > 0``; ``f``
        even.
    F_one_positive_zero, F_negative_below_b, F_increasing_above_b, F_unbounded : Hypothesis
        Exactly one positive zero ``b``; ``F < 0`` on ``(0, b)``; ``F > 0`` and
        nondecreasing for ``x > b``; ``F -> oo``.
    b : sympy expression or None
        The positive zero of ``F``.
    """

    f: sp.Expr
    g: sp.Expr
    F: sp.Expr
    smooth: Hypothesis
    g_odd: Hypothesis
    g_positive: Hypothesis
    f_even: Hypothesis
    F_one_positive_zero: Hypothesis
    F_negative_below_b: Hypothesis
    F_increasing_above_b: Hypothesis
    F_unbounded: Hypothesis
    b: sp.Expr | None

    @property
    def hypotheses(self) -> list[Hypothesis]:
        """All hypotheses, in the textbook's order."""
        return [self.smooth, self.g_odd, self.g_positive, self.f_even, self.F_one_positive_zero,
                self.F_negative_below_b, self.F_increasing_above_b, self.F_unbounded]

    @property
    def holds(self) -> bool:
        """True when every hypothesis was established: then there is exactly one limit
        cycle, and it is stable."""
        return all(h.holds is True for h in self.hypotheses)

    @property
    def failed(self) -> list[str]:
        """Names of the hypotheses that fail."""
        return [h.name for h in self.hypotheses if h.holds is False]

    @property
    def b_value(self) -> float | None:
        """``b`` as a float (None when there is no unique positive zero or it has parameters)."""
        if self.b is None or self.b.free_symbols:
            return None
        return float(self.b)

    def __str__(self) -> str:
        mark = {True: "holds", False: "FAILS", None: "undecided"}
        lines = [f"Liénard check: f = {self.f}, g = {self.g}, F = {self.F}"]
        lines += [f"  {mark[h.holds]:9s} {h.statement}: {h.reason}" for h in self.hypotheses]
        lines.append(f"  => {'exactly one limit cycle, stable' if self.holds else 'not shown'}")
        return "\n".join(lines)


# -- numerical fallbacks -------------------------------------------------------------------------
_PARAM_VALUES = (0.5, 1.0, 2.0)

_GRID = np.unique(np.concatenate([np.linspace(-60.0, 60.0, 24001),
                                  np.geomspace(1e-6, 1e3, 600), -np.geomspace(1e-6, 1e3, 600)]))


def _numeric(expr: sp.Expr) -> list[Callable[[np.ndarray], np.ndarray]]:
    """Numpy functions of x for the expression, one per trial value of the parameters."""
    params = sorted((s for s in expr.free_symbols if s != X), key=lambda s: s.name)
    out = []
    for value in _PARAM_VALUES if params else (None,):
        e = expr.subs({p: value for p in params}) if params else expr
        fn = sp.lambdify(X, e, modules=["scipy", "numpy"])

        def call(x: np.ndarray, fn: Callable[..., Any] = fn, e: sp.Expr = e) -> np.ndarray:
            with np.errstate(all="ignore"):
                try:
                    return np.asarray(fn(x), dtype=float) + 0.0 * x
                except (TypeError, ValueError):  # a function without a numpy version
                    return np.array([float(sp.N(e.subs(X, sp.Float(v)))) for v in np.ravel(x)])

        out.append(call)
    return out


def _sampled(expr: sp.Expr) -> str:
    params = sorted(s.name for s in expr.free_symbols if s != X)
    where = f"{_GRID.size} points in [-60, 60]"
    if params:
        where += f", parameters {', '.join(params)} in {_PARAM_VALUES}"
    return f"sympy could not decide; sampled at {where}"


def _nearest(xs: np.ndarray, bad: np.ndarray) -> float:
    """The flagged sample closest to 0 (a short counterexample)."""
    cand = xs[bad]
    return float(cand[np.argmin(np.abs(cand))])


def _safe(fn: Callable[[], Any]) -> Any:
    try:
        return fn()
    except Exception:  # sympy raises many kinds of errors on hard input
        return None


# -- the individual checks ----------------------------------------------------------------------
def _continuity(expr: sp.Expr, label: str) -> tuple[bool | None, str, str]:
    dom = _safe(lambda: continuous_domain(expr, X, sp.S.Reals))
    if dom is not None:
        if dom == sp.S.Reals:
            return True, "", "symbolic"
        return False, f"{label} = {expr} is not continuous on {sp.S.Reals - dom}", "symbolic"
    # sign, Heaviside, ...: look for a jump where their argument vanishes
    kinks = [a.args[0] for a in expr.atoms(sp.sign, sp.Heaviside, sp.floor, sp.ceiling)]
    for arg in kinks:
        roots = _safe(lambda arg=arg: sp.solveset(arg, X, sp.S.Reals))
        if isinstance(roots, sp.FiniteSet):
            for r in roots:
                if r.free_symbols:
                    continue
                for fn in _numeric(expr):
                    h = 1e-7 * (1 + abs(float(r)))
                    lo, hi = fn(np.array([float(r) - h])), fn(np.array([float(r) + h]))
                    if abs(hi[0] - lo[0]) > 1e-6 * (1 + abs(lo[0])):
                        return False, f"{label} = {expr} jumps at x = {r}", "symbolic"
    for fn in _numeric(expr):
        y = fn(_GRID)
        if not np.all(np.isfinite(y)):
            k = int(np.argmax(~np.isfinite(y)))
            return False, f"{label} = {expr} is not finite at x = {_GRID[k]:.6g}", "sampling"
        jumps = np.abs(np.diff(y)) / (1 + np.abs(y[:-1]))
        if np.max(jumps) > 0.5:
            k = int(np.argmax(jumps))
            return False, f"{label} = {expr} seems to jump near x = {_GRID[k]:.6g}", "sampling"
    return True, f"{_sampled(expr)} for {label}", "sampling"


def _hypothesis_smooth(f: sp.Expr, g: sp.Expr) -> Hypothesis:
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


def _hypothesis_parity(expr: sp.Expr, label: str, odd: bool) -> Hypothesis:
    word = "odd" if odd else "even"
    name = f"{label}_{word}"
    statement = f"{label} is {word}"
    mirrored = expr.subs(X, -X)
    diff = _safe(lambda: sp.simplify(mirrored + expr if odd else mirrored - expr))
    if diff == 0:
        return Hypothesis(name, statement, True, f"{label}(-x) = {'-' if odd else ''}{label}(x)",
                          "symbolic")
    test = mirrored + expr if odd else mirrored - expr
    for fn in _numeric(test):
        y = np.abs(fn(_GRID))
        scale = 1 + np.abs(_numeric(expr)[0](_GRID))
        with np.errstate(all="ignore"):
            rel = np.where(np.isfinite(y / scale), y / scale, 0.0)
        bad = (rel > 1e-9) | (np.isfinite(scale) & ~np.isfinite(y))
        if np.any(bad):
            near = bad & (np.abs(_GRID) <= 5)
            x0 = _GRID[int(np.argmax(np.where(near, rel, -1.0)))] if np.any(near) else (
                _nearest(_GRID, bad))
            sign = "-" if odd else ""
            return Hypothesis(name, statement, False,
                              f"{label}(-x) != {sign}{label}(x), e.g. at x = {x0:.6g}", "sampling")
    return Hypothesis(name, statement, True, _sampled(expr), "sampling")


def _hypothesis_g_positive(g: sp.Expr) -> Hypothesis:
    statement = "g(x) > 0 for x > 0"
    half = sp.Interval.open(0, sp.oo)
    pos = _safe(lambda: sp.solveset(g > 0, X, half))
    if isinstance(pos, sp.Set) and not isinstance(pos, sp.ConditionSet):
        if pos == half:
            return Hypothesis("g_positive", statement, True, "solveset: g > 0 on (0, oo)",
                              "symbolic")
        rest = _safe(lambda: half - pos)
        example = _safe(lambda: _point_of(rest))
        where = f" (e.g. x = {example})" if example is not None else f" on {rest}"
        return Hypothesis("g_positive", statement, False, f"g <= 0 somewhere in x > 0{where}",
                          "symbolic")
    xs = _GRID[_GRID > 0]
    for fn in _numeric(g):
        bad = ~(fn(xs) > 0)
        if np.any(bad):
            return Hypothesis("g_positive", statement, False,
                              f"g <= 0 at x = {_nearest(xs, bad):.6g}", "sampling")
    return Hypothesis("g_positive", statement, True, _sampled(g), "sampling")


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


def _antiderivative(f: sp.Expr) -> sp.Expr:
    F = _safe(lambda: sp.integrate(f, (X, 0, X)))
    if F is None or F.has(sp.Integral):
        return sp.Integral(f, (sp.Dummy("s"), 0, X)) if F is None else F
    return F


def _F_numeric(f: sp.Expr, F: sp.Expr) -> list[Callable[[np.ndarray], np.ndarray]]:
    if not F.has(sp.Integral):
        return _numeric(F)
    out = []
    for fn in _numeric(f):
        def Fn(x: np.ndarray, fn: Callable[[np.ndarray], np.ndarray] = fn) -> np.ndarray:
            g = lambda s: float(fn(np.array([s]))[0])  # noqa: E731
            return np.array([quad(g, 0.0, float(v), limit=200)[0] for v in np.ravel(x)])

        out.append(Fn)
    return out


def _positive_zeros(f: sp.Expr, F: sp.Expr) -> tuple[list[sp.Expr] | None, bool, str]:
    """The positive zeros of F: (zeros, infinitely_many, method)."""
    z = None if F.has(sp.Integral) else _safe(
        lambda: sp.solveset(F, X, sp.Interval.open(0, sp.oo)))
    if isinstance(z, sp.FiniteSet):
        return sorted(z.args, key=lambda v: float(v.subs({s: 1 for s in v.free_symbols}))), \
            False, "symbolic"
    if isinstance(z, sp.Set) and z.is_empty:
        return [], False, "symbolic"
    if isinstance(z, sp.Set) and not isinstance(z, sp.ConditionSet) and z.is_finite_set is False:
        return None, True, "symbolic"
    # sampling: sign changes on (0, 60], refined (per trial value of the parameters)
    xs = np.linspace(1e-3, 60.0, 600) if F.has(sp.Integral) else _GRID[_GRID > 0]
    results = []
    for fn in _F_numeric(f, F):
        y = fn(xs)
        idx = np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]
        results.append([brentq(lambda s, fn=fn: float(fn(np.array([s]))[0]), xs[i], xs[i + 1])
                        for i in idx])
    if len({len(r) for r in results}) != 1:
        return None, False, "sampling"
    return [sp.Float(v) for v in results[len(results) // 2]], False, "sampling in (0, 60]"


def lienard_conditions(
    f: sp.Expr | str | float, g: sp.Expr | str | float, *, params: Mapping[str, float] | None = None
) -> LienardConditions:
    """Check the hypotheses of Liénard's theorem for ``x'' + f(x) x' + g(x) = 0``.

    Parameters
    ----------
    f, g : sympy expression in ``x``, string, or number
        Damping coefficient and restoring force. Strings are parsed by
        :func:`parse_expression` (a whitelist, never ``eval``). Other symbols are
        parameters, taken positive.
    params : mapping, optional
        Numerical values for some or all parameters.

    Returns
    -------
    LienardConditions
        Each hypothesis with ``holds``, a reason and the method; ``.holds`` overall and the
        positive zero ``b`` of ``F``.

    Examples
    --------
    >>> lienard_conditions("mu*(x**2 - 1)", "x").b                # van der Pol, any mu > 0
    sqrt(3)
    >>> res = lienard_conditions("mu*(abs(x) - 1)", "x")           # textbook Exercise 5.10
    >>> res.holds, res.failed
    (False, ['smooth'])
    >>> lienard_conditions("2*delta", "sin(x)").failed             # the damped pendulum
    ['g_positive', 'F_one_positive_zero']
    """
    params = dict(params or {})
    for k, v in params.items():
        if not isinstance(k, str) or isinstance(v, bool) or not isinstance(v, (int, float)) or (
                not math.isfinite(v)):
            raise ValueError(f"params must map names to finite numbers, got {k!r}: {v!r}")
    f = _to_expr(f, "f", params)
    g = _to_expr(g, "g", params)
    F = _antiderivative(f)
    smooth = _hypothesis_smooth(f, g)
    g_odd = _hypothesis_parity(g, "g", odd=True)
    g_pos = _hypothesis_g_positive(g)
    f_even = _hypothesis_parity(f, "f", odd=False)

    st1 = "F has exactly one positive zero b"
    st2, st3 = "F < 0 on (0, b)", "F > 0 and nondecreasing for x > b"
    if F.has(sp.oo, -sp.oo, sp.zoo, sp.nan):
        why = "F = int_0^x f diverges (f is not integrable at 0)"
        na = Hypothesis("F_negative_below_b", st2, None, why, "n/a")
        return LienardConditions(
            f, g, F, smooth, g_odd, g_pos, f_even,
            Hypothesis("F_one_positive_zero", st1, False, why, "symbolic"), na,
            Hypothesis("F_increasing_above_b", st3, None, why, "n/a"),
            Hypothesis("F_unbounded", "F(x) -> oo as x -> oo", None, why, "n/a"), None,
        )
    zeros, infinite, zmethod = _positive_zeros(f, F)
    b = None
    if infinite:
        h1 = Hypothesis("F_one_positive_zero", st1, False, "F has infinitely many positive zeros",
                        zmethod)
    elif zeros is None:
        h1 = Hypothesis("F_one_positive_zero", st1, None,
                        "the zeros depend on the parameters", zmethod)
    elif len(zeros) == 1:
        b = zeros[0]
        h1 = Hypothesis("F_one_positive_zero", st1, True, f"b = {b}", zmethod.split()[0])
    else:
        shown = ", ".join(f"{float(z):.6g}" for z in zeros[:4]) if zeros else "none"
        where = " in (0, 60]" if zmethod != "symbolic" else ""
        h1 = Hypothesis("F_one_positive_zero", st1, False,
                        f"F has {len(zeros)} positive zeros{where} ({shown}"
                        f"{', ...' if len(zeros) > 4 else ''})", zmethod)
    if b is None:
        h2 = Hypothesis("F_negative_below_b", st2, None, "no unique positive zero b", "n/a")
        h3 = Hypothesis("F_increasing_above_b", st3, None, "no unique positive zero b", "n/a")
    else:
        h2 = _hypothesis_sign_below(f, F, b, st2)
        h3 = _hypothesis_above(f, F, b, st3)
    h4 = _hypothesis_unbounded(f, F)
    return LienardConditions(f, g, F, smooth, g_odd, g_pos, f_even, h1, h2, h3, h4, b)


def _sign_at(expr: sp.Expr, point: sp.Expr, fns: list[Callable[[np.ndarray], np.ndarray]]
             ) -> tuple[int | None, str]:
    value = None if expr.has(sp.Integral) else _safe(lambda: sp.simplify(expr.subs(X, point)))
    if value is not None:
        if value.is_positive:
            return 1, "symbolic"
        if value.is_negative:
            return -1, "symbolic"
        if value.is_zero:
            return 0, "symbolic"
    pts = [float(point.subs({s: v for s in point.free_symbols}))
           for v in (_PARAM_VALUES if point.free_symbols else (1.0,))]
    signs = {int(np.sign(fn(np.array([p]))[0])) for fn, p in zip(fns, pts * len(fns), strict=False)}
    return (signs.pop() if len(signs) == 1 else None), "sampling"


def _hypothesis_sign_below(f: sp.Expr, F: sp.Expr, b: sp.Expr, statement: str) -> Hypothesis:
    # F has no zero in (0, b): its sign there is the sign at b/2
    s, method = _sign_at(F, b / 2, _F_numeric(f, F))
    if s == -1:
        return Hypothesis("F_negative_below_b", statement, True, "F(b/2) < 0, no zero in (0, b)",
                          method)
    if s is None:
        return Hypothesis("F_negative_below_b", statement, None, "sign of F(b/2) undecided", method)
    return Hypothesis("F_negative_below_b", statement, False, "F(b/2) >= 0", method)


def _hypothesis_above(f: sp.Expr, F: sp.Expr, b: sp.Expr, statement: str) -> Hypothesis:
    s, method = _sign_at(F, b + 1, _F_numeric(f, F))
    if s != 1:
        why = "F(b + 1) <= 0" if s is not None else "sign of F(b + 1) undecided"
        return Hypothesis("F_increasing_above_b", statement, False if s is not None else None,
                          why, method)
    neg = _safe(lambda: sp.solveset(f < 0, X, sp.Interval.open(b, sp.oo)))
    if isinstance(neg, sp.Set) and not isinstance(neg, sp.ConditionSet):
        if neg.is_empty:
            return Hypothesis("F_increasing_above_b", statement, True,
                              "F(b + 1) > 0 and f = F' >= 0 on (b, oo)", "symbolic")
        return Hypothesis("F_increasing_above_b", statement, False,
                          f"F decreases where f < 0: {neg}", "symbolic")
    for fn, bv in zip(_numeric(f), _b_values(b), strict=False):
        xs = _GRID[_GRID > bv]
        bad = fn(xs) < -1e-12
        if np.any(bad):
            return Hypothesis("F_increasing_above_b", statement, False,
                              f"f < 0 at x = {xs[int(np.argmax(bad))]:.6g} > b", "sampling")
    return Hypothesis("F_increasing_above_b", statement, True, _sampled(f), "sampling")


def _b_values(b: sp.Expr) -> list[float]:
    if not b.free_symbols:
        return [float(b)] * len(_PARAM_VALUES)
    return [float(b.subs({s: v for s in b.free_symbols})) for v in _PARAM_VALUES]


def _hypothesis_unbounded(f: sp.Expr, F: sp.Expr) -> Hypothesis:
    statement = "F(x) -> oo as x -> oo"
    lim = None if F.has(sp.Integral) else _safe(lambda: sp.limit(F, X, sp.oo))
    if lim is not None and lim != sp.nan:
        if lim == sp.oo:
            return Hypothesis("F_unbounded", statement, True, "limit(F, x, oo) = oo", "symbolic")
        return Hypothesis("F_unbounded", statement, False, f"limit(F, x, oo) = {lim}", "symbolic")
    xs = np.array([1e1, 1e2, 1e3, 1e4])
    for fn in _F_numeric(f, F):
        y = fn(xs)
        if not (np.all(np.diff(y) > 0) and y[-1] > 10 * abs(y[0]) + 1):
            return Hypothesis("F_unbounded", statement, False,
                              f"F at x = 10, ..., 1e4: {np.array2string(y, precision=3)}",
                              "sampling")
    return Hypothesis("F_unbounded", statement, True,
                      "sympy could not decide; F grows steadily at x = 10 ... 1e4 (sampled)",
                      "sampling")
