"""The page check table: every textbook number a chapter reproduces, with its verdict.

A chapter registers each value it computes next to the value the textbook prints, then calls
:meth:`CheckTable.show` in its last cell. The table is rendered on the page, and ``show``
raises :class:`CheckFailure` if any entry fails, so that the executed build fails.

Tolerances come from the textbook's printed precision: ``"6.312"`` means the textbook
rounded to three decimals, so the computed value must lie within ±0.0005 of 6.312. A value
the textbook gives exactly (``9``, ``sqrt(7)``, ``3/8``) is compared to floating-point
accuracy. Formulas are compared exactly with SymPy. Where the textbook is wrong, the entry
records an *erratum*: both values are shown and the check uses the corrected value.

Examples
--------
>>> t = CheckTable("demo")
>>> t.number("period of Exercise 5.3", "6.312", 6.31204)
>>> t.formula("omega_1", "3*eps*a**2/8", sympy.Rational(3, 8) * eps_ * a_**2)
>>> t.ok
True
>>> t.number("wrong", "6.312", 6.3130)
>>> t.ok
False
"""

from __future__ import annotations

import html
import json
import re
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from typing import Any

import sympy
from sympy.core.function import AppliedUndef
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

from oscillators.core import validate as _validate

__all__ = ["CheckEntry", "CheckFailure", "CheckTable", "printed_tolerance"]

# symbols for the doctest above (not exported)
eps_, a_ = sympy.symbols("eps a")

_NUMBER = re.compile(r"^\s*[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?\s*$")


class CheckFailure(AssertionError):
    """Raised by :meth:`CheckTable.show` when an entry does not match the textbook."""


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
    if not isinstance(printed, str) or not _NUMBER.match(printed):
        raise ValueError(f"printed must be a decimal number as a string, got {printed!r}")
    try:
        exponent = Decimal(printed.strip()).as_tuple().exponent
    except InvalidOperation:  # pragma: no cover - guarded by the regex
        raise ValueError(f"printed must be a decimal number, got {printed!r}") from None
    return float(Decimal(5) * Decimal(10) ** (int(exponent) - 1))


def _parse_formula(text: str | sympy.Basic, like: sympy.Basic | None = None) -> sympy.Expr:
    """A textbook formula typed by the chapter's author as SymPy syntax.

    Names that occur in ``like`` (the computed expression) mean its symbols and functions,
    with their assumptions, so that ``"3*eps*a**2/8"`` compares with a computed expression in
    positive symbols ``eps`` and ``a``.
    """
    if isinstance(text, sympy.Basic):
        return text
    if not isinstance(text, str):
        raise ValueError(f"a formula must be a SymPy expression or a string, got {text!r}")
    # Author-written strings (not user input): still parsed, never eval'd as Python.
    allowed = {name: getattr(sympy, name) for name in
               ("sqrt", "sin", "cos", "tan", "exp", "log", "pi", "E", "Rational", "asin",
                "acos", "atan", "besselj", "Abs", "elliptic_k", "oo", "I", "Derivative")}
    local: dict[str, Any] = dict(allowed)
    if like is not None:
        local.update({str(sym): sym for sym in like.free_symbols})
        local.update({f.func.__name__: f.func for f in like.atoms(AppliedUndef)})
    for name, call in re.findall(r"([A-Za-z_][A-Za-z_0-9]*)\s*(\()?", text):
        if name not in local:  # unknown names: functions where called, symbols elsewhere
            local[name] = sympy.Function(name) if call else sympy.Symbol(name)
    return parse_expr(text, local_dict=local, global_dict={"Integer": sympy.Integer,
                      "Float": sympy.Float, "Symbol": sympy.Symbol},
                      transformations=standard_transformations, evaluate=True)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        if value == 0 or 1e-4 <= abs(value) < 1e6:
            return f"{value:.10g}"
        return f"{value:.6e}"
    if isinstance(value, sympy.Basic):
        return str(value)
    return str(value)


@dataclass
class CheckEntry:
    """One row of the check table (named fields; see :class:`CheckTable`)."""

    name: str
    kind: str  # "number", "formula" or "value"
    textbook: str
    computed: str
    target: str  # what the computed value is compared with (the erratum if there is one)
    tolerance: str
    passed: bool
    ref: str = ""
    erratum: str | None = None
    note: str = ""

    def as_dict(self) -> dict[str, Any]:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass
class CheckTable:
    """Page-level table of textbook values and the values the page computes.

    Parameters
    ----------
    page : str
        The chapter this table belongs to (e.g. ``"5.1"`` or ``"Exercise 5.3"``).
    """

    page: str
    entries: list[CheckEntry] = field(default_factory=list)

    # -- registering ------------------------------------------------------------------
    def number(
        self,
        name: str,
        textbook: str | float | sympy.Expr,
        computed: float,
        *,
        ref: str = "",
        erratum: str | float | sympy.Expr | None = None,
        rel: float | None = None,
        note: str = "",
    ) -> None:
        """Register a numerical value.

        Parameters
        ----------
        name : str
            What the value is.
        textbook : str, float or sympy expression
            The value as the textbook prints it. A *string* of decimal digits sets the
            tolerance from its printed precision (``"6.312"`` → ±0.0005). A SymPy
            expression (``sympy.sqrt(7)``) or an int is an exact value, compared with a
            relative tolerance of 1e-9 (floating point), or ``rel`` if given.
            A Python float is refused: its printed precision is ambiguous.
        computed : float
            The value the page computed.
        ref : str
            Where the textbook states it ("Eq. (5.13)", "Exercise 5.3").
        erratum : optional
            The corrected value where the textbook is wrong; then the check uses it (with
            the same rules as ``textbook``) and the table shows both.
        rel : float, optional
            Relative tolerance for an exact textbook value whose comparison is limited by
            the numerics (say why in ``note``). Ignored for printed decimals.
        note : str
            A remark shown in the table.
        """
        value = _validate.finite("computed", computed)
        target_spec = textbook if erratum is None else erratum
        target, tol, tol_text = self._target(target_spec, rel)
        passed = abs(value - target) <= tol
        self.entries.append(CheckEntry(
            name=name, kind="number", textbook=_fmt_spec(textbook), computed=_fmt(value),
            target=_fmt_spec(target_spec), tolerance=tol_text, passed=bool(passed), ref=ref,
            erratum=None if erratum is None else _fmt_spec(erratum), note=note))

    def formula(
        self,
        name: str,
        textbook: str | sympy.Expr,
        computed: sympy.Expr,
        *,
        ref: str = "",
        erratum: str | sympy.Expr | None = None,
        note: str = "",
    ) -> None:
        """Register a closed-form result, compared exactly: ``simplify(t - c) == 0``."""
        if not isinstance(computed, sympy.Basic):
            computed = sympy.sympify(computed, strict=True)
        target = _parse_formula(textbook if erratum is None else erratum, computed)
        shown = _parse_formula(textbook, computed)
        diff = sympy.simplify(sympy.expand(target - computed))
        passed = diff == 0
        self.entries.append(CheckEntry(
            name=name, kind="formula", textbook=str(shown), computed=str(computed),
            target=str(target), tolerance="exact", passed=bool(passed), ref=ref,
            erratum=None if erratum is None else str(_parse_formula(erratum, computed)),
            note=note))

    def value(
        self, name: str, textbook: Any, computed: Any, *, ref: str = "",
        erratum: Any = None, note: str = "",
    ) -> None:
        """Register a non-numeric result (a type such as ``"saddle"``, a count, a bool).

        With ``erratum``, the computed result is compared with the corrected value.
        """
        target = textbook if erratum is None else erratum
        self.entries.append(CheckEntry(
            name=name, kind="value", textbook=str(textbook), computed=str(computed),
            target=str(target), tolerance="equal", passed=bool(target == computed),
            ref=ref, erratum=None if erratum is None else str(erratum), note=note))

    def agree(
        self, name: str, reference: float, computed: float, *, rel: float | None = None,
        abs_tol: float | None = None, ref: str = "", note: str = "",
    ) -> None:
        """Register a cross-check: two independent computations of a value that agree.

        Not a textbook value, so it is marked as a cross-check in the table. Give ``rel``
        and/or ``abs_tol`` (at least one), and say in ``note`` what the two methods are.
        """
        if rel is None and abs_tol is None:
            raise ValueError("agree needs a tolerance: give rel and/or abs_tol")
        r = _validate.finite("reference", reference)
        c = _validate.finite("computed", computed)
        tol = max(0.0 if rel is None else float(rel) * abs(r),
                  0.0 if abs_tol is None else float(abs_tol))
        parts = ([f"rel {rel:g}"] if rel is not None else []) + (
            [f"abs {abs_tol:g}"] if abs_tol is not None else [])
        self.entries.append(CheckEntry(
            name=name, kind="cross-check", textbook=f"(cross-check) {_fmt(r)}",
            computed=_fmt(c), target=_fmt(r), tolerance=" or ".join(parts),
            passed=bool(abs(c - r) <= tol), ref=ref, note=note))

    @staticmethod
    def _target(spec: Any, rel: float | None) -> tuple[float, float, str]:
        if isinstance(spec, str) and _NUMBER.match(spec):
            tol = printed_tolerance(spec)
            return float(spec), tol, f"±{tol:g} (printed)"
        if isinstance(spec, bool) or isinstance(spec, float):
            raise ValueError(
                "give the textbook value as printed (a string such as '6.312') or as an "
                f"exact value (int or SymPy expression), not the float {spec!r}")
        if isinstance(spec, (int, sympy.Basic, str)):
            exact = _parse_formula(spec) if isinstance(spec, str) else sympy.sympify(spec)
            target = _validate.finite("textbook", exact.evalf(30))
            r = 1e-9 if rel is None else float(rel)
            return target, r * max(1.0, abs(target)), f"rel {r:g} (exact)"
        raise ValueError(f"unsupported textbook value {spec!r}")

    # -- reporting --------------------------------------------------------------------
    @property
    def ok(self) -> bool:
        """True when every entry passes."""
        return all(e.passed for e in self.entries)

    @property
    def failures(self) -> list[CheckEntry]:
        """The entries that fail."""
        return [e for e in self.entries if not e.passed]

    def to_text(self) -> str:
        """A plain-text rendering (one line per entry)."""
        lines = [f"Check table, {self.page}: {len(self.entries)} entries, "
                 f"{len(self.failures)} failed"]
        for e in self.entries:
            verdict = "pass" if e.passed else "FAIL"
            extra = f" [erratum: textbook {e.textbook}]" if e.erratum else ""
            lines.append(f"  {verdict}  {e.name}: textbook {e.target}, computed {e.computed}, "
                         f"tolerance {e.tolerance}{extra}")
        return "\n".join(lines)

    def to_html(self) -> str:
        """The HTML table shown on the page; carries its rows as JSON for the coverage page."""
        rows = []
        for e in self.entries:
            verdict = "pass" if e.passed else "FAIL"
            tb = html.escape(e.textbook)
            if e.erratum:
                tb = (f"<s>{tb}</s><br><b>erratum:</b> {html.escape(e.erratum)}")
            rows.append(
                f'<tr class="osc-{verdict.lower()}"><td>{html.escape(e.name)}</td>'
                f"<td>{html.escape(e.ref)}</td><td>{tb}</td>"
                f"<td><code>{html.escape(e.computed)}</code></td>"
                f"<td>{html.escape(e.tolerance)}</td><td><b>{verdict}</b></td>"
                f"<td>{html.escape(e.note)}</td></tr>")
        payload = html.escape(json.dumps({"page": self.page,
                                          "entries": [e.as_dict() for e in self.entries]}))
        head = ("<tr><th>check</th><th>textbook</th><th>textbook value</th><th>computed</th>"
                "<th>tolerance</th><th>verdict</th><th>note</th></tr>")
        summary = (f"{len(self.entries) - len(self.failures)} of {len(self.entries)} "
                   "checks pass")
        return (f'<table class="osc-checks" data-checks="{payload}">'
                f"<caption>Check table: {html.escape(self.page)} ({summary})</caption>"
                f"<thead>{head}</thead><tbody>{''.join(rows)}</tbody></table>")

    def show(self) -> None:
        """Display the table and raise :class:`CheckFailure` if any entry fails."""
        if not self.entries:
            raise CheckFailure(f"check table {self.page!r} is empty: nothing was checked")
        try:
            from IPython.display import display
        except ImportError:  # pragma: no cover - IPython ships with the book's kernel
            print(self.to_text())
        else:
            display({"text/html": self.to_html(), "text/plain": self.to_text()}, raw=True)
        if not self.ok:
            names = ", ".join(e.name for e in self.failures)
            raise CheckFailure(f"{len(self.failures)} check(s) failed on {self.page}: {names}")


def _fmt_spec(spec: Any) -> str:
    return spec.strip() if isinstance(spec, str) else _fmt(spec)
