"""The numerical fallback of the Liénard checks: dense sampling where SymPy cannot decide.

Each hypothesis is first decided with SymPy; a SymPy call is guarded by :func:`attempt`,
whose None sends the check here. This module holds the sample grid :data:`GRID` and the
trial values :data:`PARAM_VALUES` of the parameters, numpy versions of an expression
(:func:`numeric_versions`) and of ``F = int_0^x f`` (:func:`numeric_antiderivatives`), one
per trial value, the positive zero ``b`` at those values (:func:`b_samples`), the
counterexample nearest to 0 (:func:`nearest_flagged`) and the phrase that reports a
sampled verdict (:func:`sampling_note`).

Examples
--------
>>> mu = sp.Symbol("mu", positive=True)
>>> [float(fn(np.array([2.0]))[0]) for fn in numeric_versions(mu * (X**2 - 1))]
[1.5, 3.0, 6.0]
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp
from scipy.integrate import quad

from oscillators.core.symbols import X

__all__ = [
    "GRID",
    "PARAM_VALUES",
    "attempt",
    "b_samples",
    "nearest_flagged",
    "numeric_antiderivatives",
    "numeric_versions",
    "sampling_note",
]

#: The values every parameter takes in turn when an expression is sampled.
PARAM_VALUES = (0.5, 1.0, 2.0)

#: The sample points in x: a fine uniform grid on [-60, 60], refined near 0 and out to 1e3.
GRID = np.unique(np.concatenate([np.linspace(-60.0, 60.0, 24001),
                                 np.geomspace(1e-6, 1e3, 600), -np.geomspace(1e-6, 1e3, 600)]))


def attempt(fn: Callable[[], Any]) -> Any:
    """``fn()``, or None where SymPy fails on it (then the check falls back on sampling).

    Examples
    --------
    >>> attempt(lambda: sp.solveset(X**2 - 4, X, sp.Interval.open(0, sp.oo)))
    {2}
    >>> attempt(lambda: 1 / 0) is None
    True
    """
    try:
        return fn()
    except Exception:  # sympy raises many kinds of errors on hard input
        return None


def numeric_versions(expr: sp.Expr) -> list[Callable[[np.ndarray], np.ndarray]]:
    """Numpy functions of x for the expression, one per trial value of the parameters.

    Examples
    --------
    >>> [fn(np.array([0.0, 1.0])).tolist() for fn in numeric_versions(sp.cos(X))]
    [[1.0, 0.5403023058681398]]
    """
    params = sorted((s for s in expr.free_symbols if s != X), key=lambda s: s.name)
    out = []
    for value in PARAM_VALUES if params else (None,):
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


def numeric_antiderivatives(f: sp.Expr, F: sp.Expr) -> list[Callable[[np.ndarray], np.ndarray]]:
    """Numpy functions for ``F = int_0^x f``, one per trial value of the parameters.

    They evaluate ``F`` itself, or integrate ``f`` by quadrature where SymPy left the
    integral unevaluated.

    Examples
    --------
    >>> F = sp.Integral(sp.exp(-X**4), (X, 0, X))
    >>> [round(float(fn(np.array([10.0]))[0]), 6) for fn in numeric_antiderivatives(F.args[0], F)]
    [0.906402]
    """
    if not F.has(sp.Integral):
        return numeric_versions(F)
    out = []
    for fn in numeric_versions(f):
        def Fn(x: np.ndarray, fn: Callable[[np.ndarray], np.ndarray] = fn) -> np.ndarray:
            g = lambda s: float(fn(np.array([s]))[0])  # noqa: E731
            return np.array([quad(g, 0.0, float(v), limit=200)[0] for v in np.ravel(x)])

        out.append(Fn)
    return out


def b_samples(b: sp.Expr) -> list[float]:
    """The zero ``b`` at each trial value of the parameters (the same value if it has none).

    Examples
    --------
    >>> [round(b, 6) for b in b_samples(sp.sqrt(3 * sp.Symbol("mu", positive=True)))]
    [1.224745, 1.732051, 2.44949]
    """
    if not b.free_symbols:
        return [float(b)] * len(PARAM_VALUES)
    return [float(b.subs({s: v for s in b.free_symbols})) for v in PARAM_VALUES]


def nearest_flagged(xs: np.ndarray, bad: np.ndarray) -> float:
    """The flagged sample closest to 0 (a short counterexample).

    Examples
    --------
    >>> xs = np.array([-3.0, -1.0, 0.5, 2.0])
    >>> nearest_flagged(xs, xs**2 > 0.5)
    -1.0
    """
    cand = xs[bad]
    return float(cand[np.argmin(np.abs(cand))])


def sampling_note(expr: sp.Expr) -> str:
    """The reason given for a verdict reached by sampling ``expr``.

    Examples
    --------
    >>> sampling_note(sp.Symbol("mu", positive=True) * X)
    'sympy could not decide; sampled at 25201 points in [-60, 60], parameters mu in (0.5, 1.0, 2.0)'
    """
    params = sorted(s.name for s in expr.free_symbols if s != X)
    where = f"{GRID.size} points in [-60, 60]"
    if params:
        where += f", parameters {', '.join(params)} in {PARAM_VALUES}"
    return f"sympy could not decide; sampled at {where}"
