"""The Liénard check itself: :func:`lienard_conditions`, and how it reads ``f`` and ``g``.

This module holds the entry point :func:`lienard_conditions`, which reads ``f`` and ``g``
(text through the shared whitelist grammar of :mod:`oscillators.core.formula`, never
evaluated) and runs the checks of :mod:`oscillators.analysis.lienard.f_and_g` and
:mod:`oscillators.analysis.lienard.antiderivative`, and :func:`parse_expression`, the
reading of a typed formula with the variable real and the parameters positive.

Examples
--------
>>> lienard_conditions("mu*(x**2 - 1)", "x").F
mu*x**3/3 - mu*x
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import partial
from typing import Any

import sympy as sp

from oscillators.analysis.lienard.antiderivative import antiderivative, antiderivative_hypotheses
from oscillators.analysis.lienard.f_and_g import (
    hypothesis_g_positive,
    hypothesis_parity,
    hypothesis_smooth,
)
from oscillators.analysis.lienard.results import LienardConditions
from oscillators.core.formula import to_expression
from oscillators.core.symbols import X

__all__ = ["lienard_conditions", "parse_expression"]

#: parameters in typed expressions (``mu``, ``eps``, ...) are positive symbols
_PARAMETER = partial(sp.Symbol, positive=True)


def parse_expression(text: str, variable: str = "x") -> sp.Expr:
    """Parse a formula typed by a user into a SymPy expression, without evaluating code.

    The text is read by the shared whitelist grammar (:mod:`oscillators.core.formula`):
    decimal numbers (kept exact: ``0.1`` is ``1/10``), the variable (a real symbol),
    parameter names (letters, digits, ``_``; they become positive symbols), ``pi``, ``E``,
    the operators ``+ - * / ** ^`` and parentheses, and calls of the grammar's functions
    (``sin``, ``exp``, ``sqrt``, ``abs``, ``sign``, ...). Everything else (attributes,
    indexing, strings, keywords, other functions, implicit products like ``2x``) is
    rejected with a ``ValueError``.

    Examples
    --------
    >>> parse_expression("0.5*(x^2 - 1)")
    x**2/2 - 1/2
    >>> parse_expression("__import__('os')")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    oscillators.core.grammar.FormulaError: expression: calling __import__() is not allowed (...)
    """
    if not isinstance(text, str):
        raise ValueError(f"expression must be a string, got {type(text).__name__}")
    return to_expression(text, {variable: sp.Symbol(variable, real=True)}, "expression",
                         functions=True, new_name=_PARAMETER)


def _to_expr(obj: Any, name: str, params: Mapping[str, float]) -> sp.Expr:
    """``f`` or ``g`` in the canonical ``x``, with the given parameter values substituted
    and the other parameters positive symbols."""
    if isinstance(obj, float):
        if not math.isfinite(obj):
            raise ValueError(f"{name} must be finite, got {obj!r}")
        obj = sp.nsimplify(obj)  # the simplest exact number: 1/3 for 0.333..., sqrt(2)

    def parameter(symbol: str) -> sp.Expr:
        return sp.nsimplify(params[symbol]) if symbol in params else _PARAMETER(symbol)

    return to_expression(obj, {"x": X}, name, functions=True, new_name=parameter)


def lienard_conditions(
    f: sp.Expr | str | float, g: sp.Expr | str | float, *, params: Mapping[str, float] | None = None
) -> LienardConditions:
    """Check the hypotheses of Liénard's theorem for ``x'' + f(x) x' + g(x) = 0``.

    Parameters
    ----------
    f, g : sympy expression in ``x``, string, or number
        Damping coefficient and restoring force. Strings are read by the shared whitelist
        grammar, as by :func:`parse_expression` (never ``eval``). Other symbols are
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
    if params is not None and not isinstance(params, Mapping):
        raise ValueError(f"params must be a mapping of names to finite numbers, got {params!r}")
    params = dict(params or {})
    for k, v in params.items():
        if not isinstance(k, str) or isinstance(v, bool) or not isinstance(v, (int, float)) or (
                not math.isfinite(v)):
            raise ValueError(f"params must map names to finite numbers, got {k!r}: {v!r}")
    f = _to_expr(f, "f", params)
    g = _to_expr(g, "g", params)
    F = antiderivative(f)
    smooth = hypothesis_smooth(f, g)
    g_odd = hypothesis_parity(g, "g", odd=True)
    g_pos = hypothesis_g_positive(g)
    f_even = hypothesis_parity(f, "f", odd=False)
    h1, h2, h3, h4, b = antiderivative_hypotheses(f, F)
    return LienardConditions(f, g, F, smooth, g_odd, g_pos, f_even, h1, h2, h3, h4, b)
