"""The page check table: every textbook number a chapter reproduces, with its verdict.

A chapter registers each value it computes next to the value the textbook prints, then calls
:meth:`CheckTable.show` in its last cell. The table is rendered on the page, and ``show``
raises :class:`CheckFailure` if any entry fails, so that the executed build fails.

Tolerances come from the textbook's printed precision: ``"6.312"`` means the textbook
rounded to three decimals, so the computed value must lie within ±0.0005 of 6.312. A value
the textbook gives exactly (``9``, ``sqrt(7)``, ``3/8``) is compared to floating-point
accuracy. Formulas are compared exactly with SymPy. Where the textbook is wrong, the entry
records an *erratum*: both values are shown and the check uses the corrected value.

The module holds :class:`CheckTable`, its rows :class:`CheckEntry` and
:class:`CheckFailure`. How a printed value or a typed formula is read (its tolerance, the
grammar configured for what an author writes) is :mod:`bookkit.textbook_values`.

Examples
--------
>>> import sympy
>>> eps, a = sympy.symbols("eps a", positive=True)
>>> t = CheckTable("demo")
>>> t.number("period of Exercise 5.3", "6.312", 6.31204)
>>> t.formula("omega_1", "3*eps*a**2/8", sympy.Rational(3, 8) * eps * a**2)
>>> t.ok
True
>>> t.number("wrong", "6.312", 6.3130)
>>> t.ok
False
"""

from __future__ import annotations

import html
import json
from dataclasses import dataclass, field
from typing import Any

import sympy

from bookkit.textbook_values import (
    PRINTED_NUMBER,
    format_spec,
    format_value,
    parse_textbook_formula,
    printed_tolerance,
)
from oscillators.core import validate as _validate

__all__ = ["CheckEntry", "CheckFailure", "CheckTable"]

class CheckFailure(AssertionError):
    """Raised by :meth:`CheckTable.show` when an entry does not match the textbook.

    Examples
    --------
    >>> t = CheckTable("demo")
    >>> t.value("fixed point type", "saddle", "centre")
    >>> t.show()  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    bookkit.checktable.CheckFailure: 1 check(s) failed on demo: fixed point type
    """


@dataclass
class CheckEntry:
    """One row of the check table (named fields; see :class:`CheckTable`).

    The fields are strings as shown in the table (``name``, ``kind``, ``textbook``,
    ``computed``, ``target``: what the computed value is compared with, ``tolerance``,
    ``ref``, ``erratum``: None or the corrected value, ``note``) and the verdict ``passed``.

    Examples
    --------
    >>> t = CheckTable("demo")
    >>> t.number("energy E0", "0.533", 0.5333)
    >>> entry = t.entries[0]
    >>> entry.target, entry.tolerance, entry.passed
    ('0.533', '±0.0005 (printed)', True)
    >>> sorted(entry.as_dict())[:3]
    ['computed', 'erratum', 'kind']
    """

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
        """The fields as a dictionary (the JSON rows of the rendered table)."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


@dataclass
class CheckTable:
    """Page-level table of textbook values and the values the page computes.

    Register entries with :meth:`number`, :meth:`formula`, :meth:`value` and :meth:`agree`;
    :meth:`show` renders the table and raises :class:`CheckFailure` if an entry fails.

    Parameters
    ----------
    page : str
        The chapter this table belongs to (e.g. ``"5.1"`` or ``"Exercise 5.3"``).

    Examples
    --------
    >>> a = sympy.Symbol("a", positive=True)
    >>> t = CheckTable("Exercise 5.9")
    >>> t.formula("amplitude equation", "a/8*(4 - a**2)", a * (4 - a**2) / 8)
    >>> t.number("limit-cycle amplitude", "2", 2.0004)
    >>> print(t.to_text())
    Check table, Exercise 5.9: 2 entries, 0 failed
      pass  amplitude equation: textbook a*(4 - a**2)/8, computed a*(4 - a**2)/8, tolerance exact
      pass  limit-cycle amplitude: textbook 2, computed 2.0004, tolerance ±0.5 (printed)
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
        target, tol, tol_text = self._target(
            target_spec, rel, "textbook" if erratum is None else "erratum")
        passed = abs(value - target) <= tol
        self.entries.append(CheckEntry(
            name=name, kind="number", textbook=format_spec(textbook), computed=format_value(value),
            target=format_spec(target_spec), tolerance=tol_text, passed=bool(passed), ref=ref,
            erratum=None if erratum is None else format_spec(erratum), note=note))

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
        shown = parse_textbook_formula(textbook, computed)
        corrected = (None if erratum is None
                     else parse_textbook_formula(erratum, computed, "erratum"))
        target = shown if corrected is None else corrected
        passed = sympy.simplify(sympy.expand(target - computed)) == 0
        self.entries.append(CheckEntry(
            name=name, kind="formula", textbook=str(shown), computed=str(computed),
            target=str(target), tolerance="exact", passed=bool(passed), ref=ref,
            erratum=None if corrected is None else str(corrected), note=note))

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
            name=name, kind="cross-check", textbook=f"(cross-check) {format_value(r)}",
            computed=format_value(c), target=format_value(r), tolerance=" or ".join(parts),
            passed=bool(abs(c - r) <= tol), ref=ref, note=note))

    @staticmethod
    def _target(spec: Any, rel: float | None, param: str) -> tuple[float, float, str]:
        if isinstance(spec, str) and PRINTED_NUMBER.match(spec):
            tol = printed_tolerance(spec)
            return float(spec), tol, f"±{tol:g} (printed)"
        if isinstance(spec, bool) or isinstance(spec, float):
            raise ValueError(
                "give the textbook value as printed (a string such as '6.312') or as an "
                f"exact value (int or SymPy expression), not the float {spec!r}")
        if isinstance(spec, (int, sympy.Basic, str)):
            exact = (parse_textbook_formula(spec, None, param) if isinstance(spec, str)
                     else sympy.sympify(spec))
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
