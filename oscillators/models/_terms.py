"""Building blocks shared by the model factories (not public).

Converting a force given as a SymPy expression (or a number) or a callable into a
vectorised function and its derivatives, its LaTeX, and the stiffness hint of a damped
system. The symbols of an expression are checked by the formula grammar's
:func:`~oscillators.core.formula.check_symbols`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp

from oscillators.core import validate as val
from oscillators.core.formula import check_symbols

__all__ = []

Array = np.ndarray


# -- helpers ----------------------------------------------------------------------------
def zeros_of(*args: Any) -> Array | float:
    """Zeros of the broadcast shape of ``args`` (a float for scalar input)."""
    first = args[0]
    if isinstance(first, np.ndarray) and all(
        isinstance(a, np.ndarray) and a.shape == first.shape for a in args
    ):  # arrays of one shape, as the integrators pass: no broadcasting to work out
        shape = first.shape
    else:
        shape = np.broadcast(*[np.asarray(a) for a in args]).shape
    return 0.0 if shape == () else np.zeros(shape)


def as_sympy(expr: Any, name: str, allowed: tuple[str, ...]) -> sp.Expr:
    """A SymPy expression (a number made one) in symbols named in ``allowed`` only.

    The caller's symbols are kept, whatever their assumptions.
    """
    if isinstance(expr, bool):
        raise ValueError(f"{name} must be a sympy expression, got {expr!r}")
    if isinstance(expr, int):
        expr = sp.Integer(expr)
    elif isinstance(expr, float):
        expr = sp.Float(expr)
    expr = check_symbols(expr, allowed, name)
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise ValueError(f"{name} must be finite, got {expr}")
    return expr


def lambdify_in(expr: sp.Expr, names: tuple[str, ...]) -> Callable[..., Any]:
    """A vectorised numpy function of the symbols named in ``names``."""
    syms = {s.name: s for s in expr.free_symbols}
    args = [syms.get(n, sp.Symbol(n)) for n in names]
    fn = sp.lambdify(args, expr, modules="numpy")

    def call(*vals: Any) -> Any:
        out = np.asarray(fn(*vals), dtype=float)
        return out + zeros_of(*vals)

    return call


def function_of_x(obj: Any, name: str, nderiv: int) -> tuple[list[Callable | None], Any]:
    """Callables ``[h, h', ..., h^(nderiv)]`` of x from a sympy expression or a callable.

    For a callable only ``h`` itself is known; the derivatives are None.
    """
    if isinstance(obj, (sp.Basic, int, float)):
        expr = as_sympy(obj, name, ("x",))
        # a real x, so that e.g. d|x|/dx = sign(x) can be turned into numpy code
        x = sp.Symbol("x", real=True)
        expr = expr.subs({s: x for s in expr.free_symbols if s.name == "x"})
        derivs = [sp.diff(expr, x, k) for k in range(nderiv + 1)]
        return [lambdify_in(d, ("x",)) for d in derivs], expr
    if callable(obj):
        val.probe(name, obj, 0.0)
        return [obj] + [None] * nderiv, None
    raise ValueError(f"{name} must be a sympy expression in x or a callable, got {obj!r}")


def signed_term(coef: float, term: str) -> str:
    """``" + 0.5\\,x^3"`` or ``" - 0.5\\,x^3"``: a signed LaTeX term."""
    sign = "-" if coef < 0 else "+"
    return f" {sign} {abs(coef):g}\\,{term}"


def latex_or(expr: Any, fallback: str) -> str:
    return sp.latex(expr) if expr is not None else fallback


def damping_stiffness(delta: float) -> float:
    """Ratio of the two decay rates of ``x'' + 2 delta x' + x = 0`` (1 if underdamped)."""
    d = abs(delta)
    if d <= 1:
        return 1.0
    return (d + math.sqrt(d * d - 1)) ** 2
