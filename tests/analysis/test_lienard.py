"""Liénard's theorem checker and its whitelist parser."""

import math

import pytest
import sympy as sp

import oscillators as osc
from oscillators.analysis.lienard import lienard_conditions, parse_expression

x, mu = sp.symbols("x mu")


@pytest.mark.parametrize(
    "f",
    ["mu*(x^2 - 1)", "mu*(x**2 - 1)", mu * (x**2 - 1), sp.Rational(3, 10) * (x**2 - 1),
     "1000*(x^2-1)"],
)
def test_van_der_pol_satisfies_the_theorem_with_b_sqrt3(f):
    res = lienard_conditions(f, "x")
    assert res.holds and res.failed == []
    assert res.b == sp.sqrt(3) and res.b_value == pytest.approx(math.sqrt(3))
    assert all(h.method == "symbolic" for h in res.hypotheses)
    assert sp.simplify(res.F.diff(sp.Symbol("x", real=True)) - res.f) == 0


def test_parameters_can_be_given_values():
    res = lienard_conditions("mu*(x^2 - 1)", "x", params={"mu": 2.5})
    assert res.holds and res.f.free_symbols == {sp.Symbol("x", real=True)}


def test_exercise_5_11_holds_with_fourth_root_of_5():
    res = lienard_conditions("-eps*(1 - x^4)", "x")
    assert res.holds and res.b == sp.Integer(5) ** sp.Rational(1, 4)


def test_failing_cases_name_the_hypothesis():
    # Exercise 5.12: f is not even (the cycle exists but is not symmetric)
    assert lienard_conditions("-mu*(1 + x - x^2)", "x").failed == ["f_even"]
    # Exercise 5.10: f' = mu sign(x) jumps at 0
    res = lienard_conditions("mu*(abs(x) - 1)", "x")
    assert res.failed == ["smooth"] and "x = 0" in res.smooth.reason
    # damped pendulum: g changes sign, and F has no positive zero
    assert lienard_conditions("2*delta", "sin(x)").failed == ["g_positive", "F_one_positive_zero"]
    # F with two positive zeros (1 and 2)
    res = lienard_conditions("5*x^4 - 15*x^2 + 4", "x")
    assert res.failed == ["F_one_positive_zero"]
    assert "2 positive zeros" in res.F_one_positive_zero.reason
    assert res.F_negative_below_b.holds is None and not res.holds
    # g not odd
    assert "g_odd" in lienard_conditions("x^2 - 1", "x + x^2").failed
    # F bounded: F = atan(x) - x/2 has one zero but is positive before it
    res = lienard_conditions("1/(1 + x^2) - 1/2", "x + x^3")
    assert {"F_negative_below_b", "F_unbounded"} <= set(res.failed)
    assert res.b_value == pytest.approx(2.3311223704, rel=1e-8)


def test_sampling_fallback_is_reported():
    res = lienard_conditions("cos(x)", "x")  # F = sin(x): zeros at k pi
    assert res.F_one_positive_zero.holds is False
    assert "in (0, 60]" in res.F_one_positive_zero.reason
    res = lienard_conditions("x^2 - 1", "x*abs(x)")
    assert res.smooth.holds and res.smooth.method == "sampling"
    assert "sampled" in res.smooth.reason


def test_summary_lists_every_hypothesis():
    text = str(lienard_conditions("mu*(x^2-1)", "x"))
    assert text.count("holds") == 8 and "exactly one limit cycle" in text


def test_checker_agrees_with_the_cycle_finder():
    # Liénard's conclusion for van der Pol: one stable cycle (found by limit_cycle)
    assert lienard_conditions("0.5*(x^2-1)", "x").holds
    assert osc.limit_cycle(osc.van_der_pol(0.5)).stable


# -- the parser ---------------------------------------------------------------------------------
def test_parser_accepts_formulas_exactly():
    assert parse_expression("0.1*x^3 - x") == sp.Rational(1, 10) * sp.Symbol("x", real=True) ** 3 \
        - sp.Symbol("x", real=True)
    assert parse_expression("sin(pi*x)/2 + E").has(sp.pi, sp.E)
    assert parse_expression("-(+x)") == -sp.Symbol("x", real=True)
    assert parse_expression("eps").is_positive


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os').system('echo hi')",
        "x.__class__",
        "().__class__.__bases__[0]",
        "[1, 2]",
        "lambda: 1",
        "open('f')",
        "x if x else 1",
        "'x'",
        "2x",
        "9**9**9",
        "(((9**64)**64)**64)**64",
        "x**(10**6)",
        "eval('1')",
        "sin(x, 2)",
        "sin(x=1)",
        "f(x)",
        "x < 1",
        "x " * 300,
        "1j*x",
        "_x + 1",
        "sin + 1",
    ],
)
def test_parser_rejects_everything_else(text):
    with pytest.raises(ValueError):
        parse_expression(text)


def test_parser_makes_parameters_positive_symbols():
    # the grammar itself (never evaluating the text) is tested in test_formula.py
    assert parse_expression("mu*(x^2 - 1)").free_symbols == {sp.Symbol("mu", positive=True),
                                                              sp.Symbol("x", real=True)}


def test_bad_input():
    for bad in ([1, 2], None, math.nan, True):
        with pytest.raises(ValueError):
            lienard_conditions(bad, "x")
    with pytest.raises(ValueError, match="params"):
        lienard_conditions("mu*(x^2-1)", "x", params={"mu": math.inf})
    with pytest.raises(ValueError, match="string"):
        parse_expression(3)
    with pytest.raises(ValueError):
        lienard_conditions(sp.Eq(x, 1), "x")


def test_text_is_read_by_the_shared_grammar_naming_the_argument():
    with pytest.raises(ValueError, match=r"^g: calling open"):
        lienard_conditions("x^2 - 1", "open('f')")
    with pytest.raises(ValueError, match=r"^expression: "):
        parse_expression("2x")


def test_numbers_and_parameter_values_are_exact():
    assert lienard_conditions(math.sqrt(2), "x").f == sp.sqrt(2)  # a float is identified
    res = lienard_conditions(mu * (x**2 - 1), "x", params={"mu": 0.5})
    assert res.f == (sp.Symbol("x", real=True) ** 2 - 1) / 2
