"""How the check table reads what the textbook prints: numbers, their precision, formulas.

A printed decimal such as ``"6.312"`` carries its own tolerance, half a unit in its last
digit (:func:`printed_tolerance`). A formula typed by the chapter's author is read by the
package's one whitelist grammar (:mod:`oscillators.core.formula`), configured for what the
textbook's formulas need (:func:`parse_textbook_formula`). :func:`format_value` and
:func:`format_spec` render both sides of a row.
"""

from __future__ import annotations

import re
from decimal import Decimal, InvalidOperation
from typing import Any

import sympy
from sympy.core.function import AppliedUndef

from oscillators.core.formula import FormulaError, Grammar, parse
from oscillators.core.grammar import FUNCTIONS

__all__ = [
    "PRINTED_NUMBER",
    "TEXTBOOK_CONSTANTS",
    "TEXTBOOK_FUNCTIONS",
    "format_spec",
    "format_value",
    "parse_textbook_formula",
    "printed_tolerance",
]

#: A decimal number as a textbook prints it.
PRINTED_NUMBER = re.compile(r"^\s*[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?\s*$")

#: The functions a textbook formula may call by name (any other call is an undefined
#: function): some of the grammar's, and what the textbook's formulas need besides.
TEXTBOOK_FUNCTIONS = {
    **{n: FUNCTIONS[n] for n in "sqrt sin cos tan exp log asin acos atan besselj Abs".split()},
    "elliptic_k": (sympy.elliptic_k, 1), "Rational": (sympy.Rational, 2),
    "Derivative": (sympy.Derivative, None),
}

#: The constants a textbook formula may name.
TEXTBOOK_CONSTANTS = {"pi": sympy.pi, "E": sympy.E, "oo": sympy.oo, "I": sympy.I}


def printed_tolerance(printed: str) -> float:
    """Half a unit in the last digit the textbook printed.

    Parameters
    ----------
    printed : str
        A decimal number as printed, e.g. ``"6.312"``, ``"-1.0718"``, ``"2"``, ``"1.2e-3"``.

    Returns
    -------
    float
        ``0.5 * 10**(-decimals)``, scaled by the exponent when there is one.

    Examples
    --------
    >>> printed_tolerance("6.312")
    0.0005
    >>> printed_tolerance("-1.0718")
    5e-05
    >>> printed_tolerance("10.1735")
    5e-05
    >>> printed_tolerance("3")
    0.5
    """
    if not isinstance(printed, str) or not PRINTED_NUMBER.match(printed):
        raise ValueError(f"printed must be a decimal number as a string, got {printed!r}")
    try:
        exponent = Decimal(printed.strip()).as_tuple().exponent
    except InvalidOperation:  # pragma: no cover - guarded by the regex
        raise ValueError(f"printed must be a decimal number, got {printed!r}") from None
    return float(Decimal(5) * Decimal(10) ** (int(exponent) - 1))


def parse_textbook_formula(
    text: str | sympy.Basic, like: sympy.Basic | None = None, param: str = "textbook"
) -> sympy.Expr:
    """A textbook formula typed by the chapter's author, read by the shared grammar.

    Besides arithmetic and the usual functions it knows ``Derivative(x(t), (t, 2))``,
    ``elliptic_k``, ``oo``, ``I`` and symbolic exponents. Names that occur in ``like`` (the
    computed expression) mean its symbols and functions, with their assumptions, so that
    ``"3*eps*a**2/8"`` compares with a computed expression in positive ``eps`` and ``a``;
    other names are plain symbols, other calls undefined functions (``x_1(tau)``). Decimals
    are exact. ``param`` names the argument in the messages.

    Examples
    --------
    >>> import sympy
    >>> eps, a = sympy.symbols("eps a", positive=True)
    >>> f = parse_textbook_formula("3*eps*a**2/8", like=eps * a)
    >>> f.free_symbols == {eps, a}
    True
    """
    if isinstance(text, sympy.Basic):
        return text
    if not isinstance(text, str):
        raise ValueError(f"{param} must be a SymPy expression or a string, got {text!r}")
    names: dict[str, sympy.Basic] = {}
    functions = dict(TEXTBOOK_FUNCTIONS)
    if like is not None:
        names = {str(sym): sym for sym in like.free_symbols}
        functions.update({f.func.__name__: (f.func, None) for f in like.atoms(AppliedUndef)})
    grammar = Grammar(names=names, functions=functions, constants=TEXTBOOK_CONSTANTS,
                      new_name=sympy.Symbol, new_function=sympy.Function, tuples=True,
                      symbolic_exponents=True, require_finite=False, max_chars=2000,
                      max_nodes=1000)
    try:
        return parse(text, grammar)
    except FormulaError as exc:
        raise FormulaError(f"{param}: {exc}") from None


def format_value(value: Any) -> str:
    """A computed value as the table shows it: ten significant digits, or SymPy's text.

    Examples
    --------
    >>> format_value(6.312041234567), format_value(1.5e-7)
    ('6.312041235', '1.500000e-07')
    """
    if isinstance(value, float):
        if value == 0 or 1e-4 <= abs(value) < 1e6:
            return f"{value:.10g}"
        return f"{value:.6e}"
    return str(value)


def format_spec(spec: Any) -> str:
    """A textbook value as the table shows it: a printed string as printed.

    Examples
    --------
    >>> format_spec(" 6.312 "), format_spec(3)
    ('6.312', '3')
    """
    return spec.strip() if isinstance(spec, str) else format_value(spec)
