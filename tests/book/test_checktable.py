"""The page check table: failing entries raise, tolerances follow the printed precision."""

import html
import json

import pytest
import sympy

from bookkit.checktable import CheckFailure, CheckTable
from bookkit.sphinxext import CHECK_TABLE_HTML
from bookkit.textbook_values import printed_tolerance


@pytest.mark.parametrize(
    ("printed", "tol"),
    [
        ("6.312", 5e-4),
        ("-1.0718", 5e-5),
        ("10.1735", 5e-5),
        ("2", 0.5),
        ("0.533", 5e-4),
        ("1.2e-3", 5e-5),
        ("2.736", 5e-4),
        ("3.83171", 5e-6),
    ],
)
def test_tolerance_is_half_a_unit_in_the_last_printed_digit(printed, tol):
    assert printed_tolerance(printed) == pytest.approx(tol, rel=1e-12)


@pytest.mark.parametrize("bad", ["", "abc", "6.3.1", "1/2", None, 6.312])
def test_tolerance_rejects_what_is_not_a_printed_number(bad):
    with pytest.raises(ValueError, match="printed"):
        printed_tolerance(bad)


def test_printed_value_inside_and_outside_its_precision():
    t = CheckTable("test")
    t.number("inside", "6.312", 6.31249, ref="Ex. 5.3")
    t.number("edge below", "6.312", 6.3115001, ref="Ex. 5.3")
    assert t.ok
    t.number("outside", "6.312", 6.3126, ref="Ex. 5.3")
    assert not t.ok
    assert [e.name for e in t.failures] == ["outside"]


def test_a_failing_entry_raises_on_show():
    t = CheckTable("test")
    t.number("good", "2", 2.3, ref="Ex. 5.3", reason="a test of the verdict only")
    t.number("bad", "0.533", 0.5, ref="Ex. 5.3")
    with pytest.raises(CheckFailure, match="bad"):
        t.show()


def test_a_passing_table_shows_without_raising(capsys):
    t = CheckTable("test")
    t.number("period", "6.312", 6.3120, ref="Ex. 5.3")
    t.show()


def test_an_empty_table_is_an_error():
    with pytest.raises(CheckFailure, match="empty"):
        CheckTable("test").show()


def test_exact_values_are_compared_to_floating_point_accuracy():
    t = CheckTable("test")
    t.number("sqrt 7", sympy.sqrt(7), 7**0.5, ref="Ex. 5.3")
    t.number("nine", 9, 9.0, ref="Ex. 5.3")
    assert t.ok
    t.number("sqrt 7 rounded", sympy.sqrt(7), 2.6458, ref="Ex. 5.3")  # close, but not exact
    assert not t.ok


def test_a_float_textbook_value_is_refused_as_ambiguous():
    with pytest.raises(ValueError, match="as printed"):
        CheckTable("test").number("x", 6.312, 6.312, ref="Ex. 5.3")


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "x", None])
def test_non_finite_computed_values_are_refused(bad):
    with pytest.raises(ValueError, match="computed"):
        CheckTable("test").number("x", "1.0", bad, ref="Ex. 5.3")


def test_formulas_compare_exactly():
    eps, a = sympy.symbols("eps a")
    t = CheckTable("test")
    t.formula("omega1", "3*eps*a**2/8", sympy.Rational(3, 8) * eps * a**2, ref="Ex. 5.3")
    t.formula(
        "trig identity",
        "cos(3*x)",
        4 * sympy.cos(sympy.Symbol("x")) ** 3 - 3 * sympy.cos(sympy.Symbol("x")),
        ref="Ex. 5.3",
    )
    assert t.ok
    t.formula("wrong coefficient", "3*eps*a**2/8", sympy.Rational(3, 7) * eps * a**2, ref="Ex. 5.3")
    assert not t.ok


def test_an_erratum_is_checked_against_the_corrected_value():
    t = CheckTable("test")
    t.number("misprint", "1.500", 1.25, erratum="1.250", ref="Ex. 5.3")
    assert t.ok
    assert t.entries[0].textbook == "1.500" and t.entries[0].erratum == "1.250"
    t.number("misprint kept", "1.500", 1.5, erratum="1.250", ref="Ex. 5.3")
    assert not t.ok


def test_value_entries():
    t = CheckTable("test")
    t.value("type", "saddle", "saddle", ref="Ex. 5.3")
    t.value("count", 5, 5, ref="Ex. 5.3")
    assert t.ok
    t.value("type", "saddle", "centre", ref="Ex. 5.3")
    assert not t.ok


def test_html_carries_rows_for_the_coverage_page():
    t = CheckTable("Section 5.1")
    t.number("period", "6.312", 6.3121, ref="Exercise 5.3")
    match = CHECK_TABLE_HTML.search(t.to_html())
    data = json.loads(html.unescape(match.group(1)))
    assert data["page"] == "Section 5.1"
    assert data["entries"][0]["name"] == "period" and data["entries"][0]["passed"] is True
    assert "pass" in t.to_text()


def test_formulas_may_contain_functions_and_derivatives():
    t, g, length = sympy.symbols("t g l")
    phi = sympy.Function("varphi")(t)
    t_ = CheckTable("test")
    t_.formula("pendulum", "Derivative(varphi(t), (t, 2)) + g/l*sin(varphi(t))",
               phi.diff(t, 2) + g / length * sympy.sin(phi), ref="Ex. 5.3")
    assert t_.ok


def test_formula_names_refer_to_the_computed_symbols_with_their_assumptions():
    eps, a = sympy.symbols("eps a", positive=True)
    t_ = CheckTable("test")
    t_.formula("sqrt needs positivity", "a*sqrt(eps)", sympy.sqrt(eps * a**2), ref="Ex. 5.3")
    assert t_.ok


def test_value_with_an_erratum_compares_with_the_correction():
    t = CheckTable("test")
    t.value("bifurcation", "saddle-node", "pitchfork", erratum="pitchfork", ref="Ex. 5.3")
    assert t.ok and t.entries[0].erratum == "pitchfork"
    t.value("bifurcation", "saddle-node", "saddle-node", erratum="pitchfork", ref="Ex. 5.3")
    assert not t.ok


def test_cross_checks_need_a_tolerance_and_can_fail():
    t = CheckTable("test")
    t.agree("period: simulation vs quadrature", 6.3116, 6.31160001, rel=1e-8)
    assert t.ok and t.entries[0].source == "cross-check"
    t.agree("too far", 6.3116, 6.3117, rel=1e-8)
    assert not t.ok
    with pytest.raises(ValueError, match="tolerance"):
        t.agree("no tolerance", 1.0, 1.0)
    with pytest.raises(ValueError, match="reference"):
        t.agree("nan", float("nan"), 1.0, rel=1e-3)


# -- the textbook formulas go through the one whitelist grammar -----------------------------
def test_textbook_formulas_are_never_evaluated(monkeypatch):
    import builtins

    import sympy.parsing.sympy_parser as sympy_parser

    def forbidden(*args, **kwargs):
        raise AssertionError("eval/sympify/parse_expr called on an authored formula")

    tau = sympy.Symbol("tau", real=True)
    x1 = sympy.Function("x_1")(tau)
    monkeypatch.setattr(builtins, "eval", forbidden)
    monkeypatch.setattr(sympy, "sympify", forbidden)
    monkeypatch.setattr(sympy_parser, "parse_expr", forbidden)
    t = CheckTable("test")
    t.formula("correction", "Derivative(x_1(tau), (tau, 2)) + x_1(tau) - cos(3*tau)/4",
              x1.diff(tau, 2) + x1 - sympy.cos(3 * tau) / 4, ref="Ex. 5.3")
    t.number("K(1/6)", "elliptic_k(1/6)", float(sympy.elliptic_k(sympy.Rational(1, 6))),
             ref="Ex. 5.3")
    assert t.ok


def test_textbook_names_unknown_calls_and_constants():
    eps = sympy.Symbol("eps", positive=True)
    t = CheckTable("test")
    # eps means the computed (positive) symbol; b is a new plain symbol; w an undefined function
    t.formula("names", "sqrt(eps**2) + b", eps + sympy.Symbol("b"), ref="Ex. 5.3")
    t.formula("undefined function", "w(eps)**2", sympy.Function("w")(eps) ** 2, ref="Ex. 5.3")
    t.formula("powers with symbols", "E**(-eps) + 2**eps", sympy.exp(-eps) + 2**eps, ref="Ex. 5.3")
    t.formula("Rational, Abs and besselj", "Rational(3, 8)*Abs(-eps) + besselj(1, eps)",
              3 * eps / 8 + sympy.besselj(1, eps), ref="Ex. 5.3")
    t.formula("oo and I", "I**2 + 1/oo", sympy.Integer(-1), ref="Ex. 5.3")
    assert t.ok, t.to_text()


def test_textbook_decimals_are_exact():
    t = CheckTable("test")
    t.formula("decimal", "0.375*a", sympy.Rational(3, 8) * sympy.Symbol("a"), ref="Ex. 5.3")
    assert t.ok and t.entries[0].textbook == "3*a/8"


@pytest.mark.parametrize("text", ["__import__('os').system('ls')", "a.__class__", "'text'",
                                  "lambda: 1", "a if a else 1", "[a, 1]", "2a", "a**(10**6)"])
def test_textbook_formulas_outside_the_grammar_are_refused_naming_the_argument(text):
    a = sympy.Symbol("a")
    with pytest.raises(ValueError, match=r"^textbook: "):
        CheckTable("test").formula("bad", text, a, ref="Ex. 5.3")
    with pytest.raises(ValueError, match=r"^erratum: "):
        CheckTable("test").formula("bad", "a", a, erratum=text, ref="Ex. 5.3")
    with pytest.raises(ValueError, match=r"^textbook: "):
        CheckTable("test").number("bad", text, 1.0, ref="Ex. 5.3")


# -- sources, where, and wide tolerances -----------------------------------------------------
def test_every_entry_says_where_its_target_comes_from():
    t = CheckTable("test")
    t.number("printed", "6.312", 6.3121, ref="Ex. 5.3")
    t.number("misprint", "1.500", 1.25, erratum="1.250", ref="Ex. 5.5")
    t.number("ours", "0.0022", 0.00221, source="own", note="from the series' next terms")
    t.agree("two methods", 1.0, 1.0 + 1e-12, rel=1e-9)
    assert [e.source for e in t.entries] == ["textbook", "erratum", "own", "cross-check"]
    own, cross = t.entries[2], t.entries[3]
    # a value the textbook does not print never sits in its column
    assert own.textbook == "" and own.reference == "0.0022"
    assert cross.textbook == "" and cross.reference == "1"
    html_text = t.to_html()
    assert "(cross-check)" not in html_text and "<th>reference</th>" in html_text


@pytest.mark.parametrize("call", [
    lambda t: t.number("x", "6.312", 6.312),
    lambda t: t.formula("x", "a", sympy.Symbol("a"), ref="  "),
    lambda t: t.value("x", "saddle", "saddle"),
    lambda t: t.number("x", "1.500", 1.25, erratum="1.250"),
])
def test_a_textbook_value_or_erratum_needs_its_place_in_the_textbook(call):
    with pytest.raises(ValueError, match="ref must say where"):
        call(CheckTable("test"))


def test_sources_are_checked():
    with pytest.raises(ValueError, match="source must be"):
        CheckTable("test").number("x", "1.0", 1.0, ref="Ex. 5.3", source="cross-check")
    with pytest.raises(ValueError, match="an erratum corrects a textbook value"):
        CheckTable("test").number("x", "1.0", 1.0, erratum="1.1", source="own")


@pytest.mark.parametrize(("textbook", "computed", "rel"), [
    ("2", 2.01, None),          # an integer read at its printed precision: +/-0.5
    ("0.5", 0.52, None),        # +/-0.05 is 10 %
    (sympy.Integer(4), 4.1, 0.1),
])
def test_a_tolerance_above_five_percent_needs_a_reason(textbook, computed, rel):
    with pytest.raises(ValueError, match="above 5 %"):
        CheckTable("test").number("wide", textbook, computed, ref="Ex. 5.9", rel=rel)
    t = CheckTable("test")
    t.number("wide", textbook, computed, ref="Ex. 5.9", rel=rel,
             reason="the textbook gives the limit; the gap is O(eps^2)")
    assert t.ok and t.entries[0].reason
    with pytest.raises(ValueError, match="above 5 %"):
        CheckTable("test").agree("wide", 1.0, 1.01, abs_tol=0.1)


def test_a_tolerance_of_five_percent_needs_no_reason():
    t = CheckTable("test")
    t.number("amplitude", "2.00", 2.004, ref="Ex. 5.9")      # +/-0.005
    t.agree("close", 100.0, 104.0, rel=0.05)
    assert t.ok


def test_recorded_numbers_are_judged_again_by_the_same_rule():
    t = CheckTable("test")
    t.number("period", "6.312", 6.3121, ref="Ex. 5.3")
    e = t.entries[0]
    assert e.judge(e.target_value) and not e.judge(e.target_value + 10 * e.tolerance_value)
    t.formula("formula", "a", sympy.Symbol("a"), ref="Ex. 5.3")
    with pytest.raises(ValueError, match="not numerical"):
        t.entries[1].judge(1.0)
