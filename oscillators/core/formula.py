"""Typed formulas read through a whitelist: the one parser behind every text input.

Students type answers into the checkers, explorers take damping laws as text, and the
analyses (``averaging("(1 - x^2)*v")``, ``lienard_conditions("mu*(x^2 - 1)", "x")``) accept
strings. All of them read the text here. It is parsed by Python's ``ast`` into a syntax
tree, and a SymPy expression is built from that tree node by node; only number literals,
the allowed names and functions, ``+ - * / **`` (``^`` too) and parentheses pass. Nothing
is ever handed to ``eval``, ``sympify`` or ``parse_expr``.

Limits keep hostile or careless input harmless: the length of the text, the number and
depth of nodes, the size of exponents, and the digits of an exact number a power may
produce (``9**9**9`` is refused at once). Decimals are kept exact as typed (``0.375`` is
``3/8``), and an expression that is not finite (``1/0``) is refused.

Examples
--------
>>> import sympy as sp
>>> x = sp.Symbol("x", real=True)
>>> parse("0.5*(x^2 - 1)", Grammar(names={"x": x}))
x**2/2 - 1/2
>>> parse("__import__('os')", Grammar(names={"x": x}))  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
oscillators.core.formula.FormulaError: calling __import__() is not allowed (allowed functions: ...)
"""

from __future__ import annotations

import ast
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

__all__ = ["FormulaError", "Grammar", "exact_number", "finite", "parse", "to_expression"]

_TRANSLATE = str.maketrans({"−": "-", "×": "*", "·": "*", "⋅": "*", "÷": "/", "^": "**"})

_SUPERSCRIPTS = {"²": "**2", "³": "**3", "⁴": "**4"}


class FormulaError(ValueError):
    """The text is not a formula of the grammar (the message says why)."""


def _besselj(order: sp.Expr, z: sp.Expr) -> sp.Expr:
    if not (order.is_Integer and abs(order) <= 64):
        raise FormulaError("the order of besselj must be a small integer")
    return sp.besselj(order, z)


def _bessel(order: int) -> Callable[[sp.Expr], sp.Expr]:
    return lambda z: sp.besselj(order, z)


#: The functions a formula may call, with their number of arguments.
FUNCTIONS: dict[str, tuple[Callable[..., sp.Expr], int]] = {
    "sin": (sp.sin, 1), "cos": (sp.cos, 1), "tan": (sp.tan, 1),
    "exp": (sp.exp, 1), "log": (sp.log, 1), "ln": (sp.log, 1),
    "sqrt": (sp.sqrt, 1), "cbrt": (sp.cbrt, 1), "abs": (sp.Abs, 1), "Abs": (sp.Abs, 1),
    "sign": (sp.sign, 1),
    "asin": (sp.asin, 1), "arcsin": (sp.asin, 1), "acos": (sp.acos, 1),
    "arccos": (sp.acos, 1), "atan": (sp.atan, 1), "arctan": (sp.atan, 1),
    "sinh": (sp.sinh, 1), "cosh": (sp.cosh, 1), "tanh": (sp.tanh, 1),
    "besselj": (_besselj, 2), "jv": (_besselj, 2),
    "J0": (_bessel(0), 1), "J1": (_bessel(1), 1), "j0": (_bessel(0), 1), "j1": (_bessel(1), 1),
}


#: The constants a formula may name.
CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi, "π": sp.pi, "E": sp.E}


@dataclass(frozen=True)
class Grammar:
    """What a formula may contain.

    Attributes
    ----------
    names : mapping
        Allowed variable names and the SymPy objects they stand for (aliases welcome:
        ``{"eps": e, "ε": e}``).
    functions : mapping
        Callable names: ``name -> (function, number of arguments)``; default
        :data:`FUNCTIONS`. A function may raise :class:`FormulaError` for bad arguments.
    constants : mapping
        Named constants (``pi``, ``π``, ``E`` by default).
    new_name : callable, optional
        What any other identifier becomes (e.g. a positive parameter symbol); by default
        other names are refused. Names starting with ``_`` and function names are never
        taken as new names.
    max_chars, max_nodes, max_depth, max_exponent, max_digits : int
        Limits: text length, syntax-tree nodes and depth, the size of an exponent, and the
        decimal digits of an exact number a power may produce.
    """

    names: Mapping[str, sp.Expr] = field(default_factory=dict)
    functions: Mapping[str, tuple[Callable[..., sp.Expr], int]] = field(
        default_factory=lambda: FUNCTIONS)
    constants: Mapping[str, sp.Expr] = field(default_factory=lambda: CONSTANTS)
    new_name: Callable[[str], sp.Expr] | None = None
    max_chars: int = 500
    max_nodes: int = 250
    max_depth: int = 40
    max_exponent: int = 64
    max_digits: int = 2000


def parse(text: str, grammar: Grammar, *, sequence: bool = False) -> Any:
    """The SymPy expression typed in ``text`` (a list of them for ``sequence=True``).

    Parameters
    ----------
    text : str
        The formula; ``^`` means power, ``− × · ÷ ² ³ ⁴`` are understood, decimals are exact.
    grammar : Grammar
        The names, functions and limits allowed.
    sequence : bool
        Accept a comma-separated list (or a bracketed one) and return a list.

    Returns
    -------
    sympy.Expr or list of sympy.Expr

    Raises
    ------
    FormulaError
        A ``ValueError`` saying what is not allowed.

    Examples
    --------
    >>> a = sp.Symbol("a", positive=True)
    >>> parse("3*a²/8, 2·a", Grammar(names={"a": a}), sequence=True)
    [3*a**2/8, 2*a]
    """
    if not isinstance(text, str):
        raise FormulaError(f"a formula must be a string, got {type(text).__name__}")
    if len(text) > grammar.max_chars:
        raise FormulaError(f"the text is longer than {grammar.max_chars} characters")
    source = text.translate(_TRANSLATE)
    for sup, rep in _SUPERSCRIPTS.items():
        source = source.replace(sup, rep)
    source = source.strip()
    if not source:
        raise FormulaError("the text is empty")
    try:
        tree = ast.parse(source, mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        raise FormulaError(
            "this is not a formula (write products with * and powers with **)"
        ) from None
    body = tree.body
    builder = _Builder(grammar)
    if isinstance(body, (ast.Tuple, ast.List)):
        if not sequence:
            raise FormulaError("give a single value, not a list")
        return [finite(builder.build(elt, 1)) for elt in body.elts]
    return finite(builder.build(body))


def exact_number(value: int | float) -> sp.Expr:
    """An int or float as an exact SymPy number, the float's decimal as typed.

    >>> exact_number(0.375)
    3/8
    """
    if isinstance(value, bool):
        raise FormulaError("True/False is not a number")
    if isinstance(value, int):
        if abs(value) >= 10**30:
            raise FormulaError("a number literal is too large")
        return sp.Integer(value)
    if not math.isfinite(value):
        raise FormulaError("the number is not finite")
    return sp.Rational(repr(value))  # the shortest decimal that rounds to it: 0.375 -> 3/8


def finite(expr: sp.Expr) -> sp.Expr:
    """``expr`` itself, if it is a finite expression (no ``zoo``, ``nan``, ``oo``)."""
    if not isinstance(expr, sp.Expr) or expr.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        raise FormulaError("the expression is not finite (division by zero?)")
    return expr


def _digits(x: sp.Rational) -> int:
    p, q = abs(int(x.p)), int(x.q)
    return max(len(str(p)), len(str(q)))


class _Builder:
    """Turn a whitelisted Python syntax tree into a SymPy expression, node by node."""

    def __init__(self, grammar: Grammar):
        self.g = grammar
        self.count = 0

    def build(self, node: ast.AST, depth: int = 0) -> sp.Expr:
        g = self.g
        self.count += 1
        if self.count > g.max_nodes or depth > g.max_depth:
            raise FormulaError("the expression is too long or too deeply nested")
        if isinstance(node, ast.Constant):
            if type(node.value) not in (int, float):
                raise FormulaError(f"{type(node.value).__name__} literals are not allowed")
            return exact_number(node.value)
        if isinstance(node, ast.Name):
            return self._name(node.id)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.UAdd, ast.USub)):
            inner = self.build(node.operand, depth + 1)
            return -inner if isinstance(node.op, ast.USub) else inner
        if isinstance(node, ast.BinOp) and isinstance(
            node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)
        ):
            left = self.build(node.left, depth + 1)
            right = self.build(node.right, depth + 1)
            if isinstance(node.op, ast.Add):
                return left + right
            if isinstance(node.op, ast.Sub):
                return left - right
            if isinstance(node.op, ast.Mult):
                return left * right
            if isinstance(node.op, ast.Div):
                return left / right
            return self._power(left, right)
        if isinstance(node, ast.Call):
            name = node.func.id if isinstance(node.func, ast.Name) else None
            if name not in g.functions:
                what = f"{name}()" if name else "this"
                allowed = ", ".join(sorted(g.functions)) or "none here"
                raise FormulaError(f"calling {what} is not allowed (allowed functions: {allowed})")
            func, nargs = g.functions[name]
            if node.keywords or len(node.args) != nargs:
                raise FormulaError(f"{name}() takes {nargs} argument(s)")
            return func(*(self.build(arg, depth + 1) for arg in node.args))
        raise FormulaError(f"{type(node).__name__} is not allowed in a formula")

    def _name(self, name: str) -> sp.Expr:
        g = self.g
        if name in g.names:
            return g.names[name]
        if name in g.constants:
            return g.constants[name]
        if g.new_name is not None and not name.startswith("_") and name not in g.functions:
            return g.new_name(name)
        if name in g.functions:
            raise FormulaError(f"{name} is a function: write {name}(...)")
        allowed = ", ".join(sorted(set(g.names) | set(g.constants)))
        raise FormulaError(f"unknown name {name!r} (allowed names: {allowed})")

    def _power(self, base: sp.Expr, exponent: sp.Expr) -> sp.Expr:
        limit = self.g.max_exponent
        if not exponent.is_Number or abs(exponent) > limit:
            raise FormulaError(f"exponents must be numbers of size at most {limit}")
        if base.is_Rational and float(abs(exponent)) * _digits(base) > self.g.max_digits:
            raise FormulaError("the number is too large")
        result = base**exponent
        for p in result.atoms(sp.Pow):
            if p.exp.is_Number and abs(p.exp) > limit:
                raise FormulaError(f"exponents must be numbers of size at most {limit}")
        return result


def to_expression(
    value: Any,
    symbols: Mapping[str, sp.Symbol],
    param: str,
    functions: bool = False,
) -> sp.Expr:
    """A SymPy expression in the canonical ``symbols`` from an expression, number or string.

    Parameters
    ----------
    value : sympy.Expr, str, int, float or Fraction
        The expression; text is read by :func:`parse` (decimals exact).
    symbols : mapping
        The allowed names and their canonical symbols, e.g. ``{"x": X}``. Free symbols of
        a SymPy expression are matched by *name* (whatever their assumptions) and replaced
        by the canonical ones; any other free symbol is an error.
    param : str
        The argument's name, for the messages.
    functions : bool
        Whether text may call the grammar's functions and name ``pi`` and ``E`` (by
        default only numbers, the symbols and arithmetic).

    Raises
    ------
    ValueError
        For anything else, with ``param`` in the message.

    Examples
    --------
    >>> x = sp.Symbol("x", real=True)
    >>> to_expression("x^3 - 0.1*x", {"x": x}, "g")
    x**3 - x/10
    >>> to_expression("sin(x)", {"x": x}, "g")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    oscillators.core.formula.FormulaError: g: calling sin() is not allowed (allowed functions: ...)
    """
    if isinstance(value, str):
        grammar = Grammar(names=symbols) if functions else Grammar(
            names=symbols, functions={}, constants={})
        try:
            expr = parse(value, grammar)
        except FormulaError as exc:
            raise FormulaError(f"{param}: {exc}") from None
    elif isinstance(value, sp.Basic):
        expr = value
    elif isinstance(value, (float, np.floating)):
        expr = sp.nsimplify(float(value), rational=True)
    elif isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        expr = sp.Integer(int(value))
    elif isinstance(value, Fraction):
        expr = sp.Rational(value.numerator, value.denominator)
    else:
        raise ValueError(
            f"{param} must be a SymPy expression or a formula string, got {type(value).__name__}"
        )
    if not isinstance(expr, sp.Expr):
        raise ValueError(f"{param} must be a scalar expression, got {expr!r}")
    extra = sorted(s.name for s in expr.free_symbols if s.name not in symbols)
    if extra:
        raise ValueError(
            f"{param} may depend on {sorted(symbols)} only, but contains {', '.join(extra)}"
        )
    expr = expr.xreplace({s: symbols[s.name] for s in expr.free_symbols})
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise ValueError(f"{param} must be finite, got {expr}")
    return expr
