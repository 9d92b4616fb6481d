"""Every check of the built book can fail, says its source, and the coverage and errata
pages report exactly what the chapters recorded.

The tables are read back from the built HTML (each check table carries its rows as JSON),
so nothing is executed again. Moving a textbook or erratum entry's target by ten times its
tolerance must make it fail: an entry that passes anyway (a zero, infinite or absurd
tolerance, a value compared with itself) cannot fail and is reported. A check whose
computed side is built from its own textbook literal is caught in the notebooks' source.
"""

from __future__ import annotations

import ast
import html
import json
import math
import re

import pytest
import sympy
from builtsite import ROOT, chapter_pages, require_site
from sympy.core.function import AppliedUndef

from bookkit.check_entry import MAX_UNEXPLAINED_TOLERANCE, SOURCES, CheckEntry
from bookkit.sphinxext import CHECK_TABLE_HTML, figure_pins
from bookkit.textbook_values import parse_textbook_formula

NOTEBOOKS = sorted((ROOT / "book").rglob("*.ipynb"))


def _recorded() -> dict[str, list[CheckEntry]]:
    site = require_site()
    out: dict[str, list[CheckEntry]] = {}
    for page in chapter_pages():
        text = (site / page).read_text(encoding="utf-8")
        for match in CHECK_TABLE_HTML.finditer(text):
            table = json.loads(html.unescape(match.group(1)))
            out.setdefault(page, []).extend(CheckEntry(**e) for e in table["entries"])
    return out


@pytest.fixture(scope="module")
def recorded() -> dict[str, list[CheckEntry]]:
    tables = _recorded()
    assert sum(map(len, tables.values())) > 400
    return tables


def _all(recorded):
    return [(page, e) for page, entries in recorded.items() for e in entries]


def _not_zero(expr: sympy.Expr) -> bool:
    """Whether ``expr`` is not identically zero: first by its value at one point of its
    symbols (a value clearly off zero proves it, and is far cheaper than simplifying),
    then, where that shows nothing (a zero there, or undefined functions), by ``simplify``."""
    if not expr.atoms(AppliedUndef, sympy.Derivative):
        symbols = sorted(expr.free_symbols, key=str)
        value = expr.subs({s: sympy.Rational(3 + k, 7 + 2 * k) for k, s in enumerate(symbols)})
        value = value.evalf(30)
        if value.is_number and value.is_finite and abs(value) > 1e-20:
            return True
    return sympy.simplify(expr) != 0


def _moved(e: CheckEntry) -> list[str]:
    """What still passes when the target moves: an empty list means the entry can fail."""
    if e.compare == "number":
        step = 10 * e.tolerance_value
        return [f"{d:+g}" for d in (step, -step) if e.judge(e.target_value + d)]
    if e.compare == "formula":
        try:
            target = parse_textbook_formula(e.target)
            computed = parse_textbook_formula(e.computed)
        except ValueError:  # not text the grammar reads back (e.g. Subs): compare as text
            return [] if e.computed != f"({e.target})*8/7" else ["*8/7"]
        shift = target / 7 if target != 0 else sympy.Rational(1, 7)
        return [] if _not_zero(target + shift - computed) else ["+1/7"]
    return [] if e.computed != f"{e.target} (moved)" else ["moved"]


def test_every_textbook_and_erratum_entry_fails_when_its_target_moves(recorded):
    stuck = [(page, e.name, _moved(e)) for page, e in _all(recorded)
             if e.source in ("textbook", "erratum") and _moved(e)]
    assert not stuck, stuck


def test_every_cross_check_and_own_number_fails_when_its_reference_moves(recorded):
    stuck = [(page, e.name) for page, e in _all(recorded)
             if e.source in ("own", "cross-check") and e.compare == "number" and _moved(e)]
    assert not stuck, stuck


def test_every_entry_has_a_known_source_and_textbook_entries_say_where(recorded):
    for page, e in _all(recorded):
        assert e.source in SOURCES, (page, e.name)
        if e.source in ("textbook", "erratum"):
            assert e.ref.strip(), (page, e.name)
        else:  # a value the textbook does not print never sits in its column
            assert e.textbook == "" and e.reference, (page, e.name)
        if e.source == "erratum":
            assert e.erratum and e.erratum != e.textbook, (page, e.name)


def test_every_wide_tolerance_says_why(recorded):
    wide = [(page, e.name, e.tolerance) for page, e in _all(recorded)
            if e.compare == "number" and e.target_value
            and e.tolerance_value > MAX_UNEXPLAINED_TOLERANCE * abs(e.target_value)
            and not e.reason.strip()]
    assert not wide, wide


def test_coverage_page_counts_what_the_chapters_recorded(recorded):
    text = re.sub(r"\s+", " ", html.unescape(re.sub(r"<[^>]+>", " ", (
        require_site() / "book" / "coverage.html").read_text(encoding="utf-8"))))
    entries = [e for _page, e in _all(recorded)]
    count = {s: sum(e.source == s for e in entries) for s in SOURCES}
    assert (f"Checks: {sum(e.passed for e in entries)} of {len(entries)} checked values "
            f"pass: {count['textbook'] + count['erratum']} textbook values checked "
            f"({count['erratum']} of them against an erratum), {count['cross-check']} "
            f"cross-checks, {count['own']} of our own.") in text


def test_errata_page_lists_every_erratum(recorded):
    text = html.unescape((require_site() / "book" / "errata.html").read_text(encoding="utf-8"))
    errata = [e for _page, e in _all(recorded) if e.source == "erratum"]
    assert errata
    for e in errata:
        assert html.unescape(e.name) in text and e.erratum in text, e.name


# -- what pins each figure ------------------------------------------------------------------
def _tests_defined() -> set[str]:
    out = set()
    for path in (ROOT / "tests").rglob("test_*.py"):
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test"):
                out.add(f"{path.relative_to(ROOT).as_posix()}::{node.name}")
    return out


def test_every_textbook_figure_names_what_checks_its_data(recorded):
    tests = _tests_defined()
    names = {page: {e.name for e in entries} for page, entries in recorded.items()}
    seen = set()
    for path in NOTEBOOKS:
        page = path.relative_to(ROOT).with_suffix(".html").as_posix()
        for figure, pins in figure_pins(json.loads(path.read_text())).items():
            if not figure.startswith("fig-5-"):
                continue
            seen.add(figure)
            assert pins, f"{figure} ({path.name}): nothing pins the data it shows"
            for pin in pins:
                kind, _, what = pin.partition(": ")
                if kind == "check":
                    assert what in names.get(page, set()), (figure, pin)
                else:
                    assert kind == "test" and what in tests, (figure, pin)
    assert seen == {f"fig-5-{n}" for n in range(1, 33)}


# -- no check computed from its own textbook literal ----------------------------------------
def _literals(node: ast.AST) -> set[str]:
    out = set()
    for n in ast.walk(node):
        if isinstance(n, ast.Constant) and isinstance(n.value, (str, int, float)) \
                and not isinstance(n.value, bool):
            out.add(str(n.value).strip())
    return out


def test_no_computed_side_contains_its_textbook_literal():
    found = []
    for path in NOTEBOOKS:
        for cell in json.loads(path.read_text())["cells"]:
            if cell["cell_type"] != "code":
                continue
            src = "".join(cell["source"])
            try:
                tree = ast.parse(src)
            except SyntaxError:
                continue
            for call in ast.walk(tree):
                if not (isinstance(call, ast.Call) and isinstance(call.func, ast.Attribute)
                        and call.func.attr in ("number", "formula", "value")
                        and len(call.args) >= 3):
                    continue
                textbook = call.args[1]
                if isinstance(textbook, ast.Constant) and isinstance(textbook.value, str):
                    literal = textbook.value.strip()
                    if len(literal) > 2 and literal in _literals(call.args[2]):
                        found.append((path.name, ast.unparse(call)[:80]))
    assert not found, found


def test_the_literal_scan_can_fail():
    call = ast.parse('checks.number("x", "6.312", float("6.312"), ref="Ex. 5.3")').body[0]
    assert "6.312" in _literals(call.value.args[2])


def test_an_entry_that_passes_wherever_its_target_moves_is_found():
    def entry(compare: str, computed: str, target: str, **numbers: float) -> CheckEntry:
        return CheckEntry(name="planted", compare=compare, source="textbook", textbook=target,
                          computed=computed, target=target, tolerance="", passed=True,
                          **numbers)

    # an infinite tolerance; a formula already one seventh off its target (so the moved
    # target matches it), with and without an undefined function; and entries that can fail
    assert _moved(entry("number", "1.0", "1.0", target_value=1.0, tolerance_value=math.inf,
                        computed_value=1.0))
    assert _moved(entry("formula", "8*eps*a**2/7", "eps*a**2"))
    assert _moved(entry("formula", "8*Derivative(x(t), t)/7", "Derivative(x(t), t)"))
    assert not _moved(entry("number", "1.0", "1.0", target_value=1.0, tolerance_value=1e-3,
                            computed_value=1.0))
    assert not _moved(entry("formula", "eps*a**2", "eps*a**2"))
    assert not _moved(entry("formula", "sqrt(1 - eps)*a", "sqrt(1 - eps)*a"))
    assert not _moved(entry("formula", "Derivative(x(t), t)", "Derivative(x(t), t)"))
