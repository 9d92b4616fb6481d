"""What the one formula parser says about text Python cannot parse (issue #19)."""

from __future__ import annotations

import pytest
import sympy as sp
from hypothesis import example, given
from hypothesis import strategies as st

from oscillators.core.formula import FormulaError, Grammar, parse
from oscillators.core.syntax_errors import describe
from oscillators.teaching import check

a = sp.Symbol("a", positive=True)
GRAMMAR = Grammar(names={"a": a, "x": sp.Symbol("x")})


@pytest.mark.parametrize(("text", "says"), [
    # trailing, leading and doubled operators
    ("a/2 - a^3/8 +", "ends with '+': a term is missing after it"),
    ("a**", "ends with '**'"),
    ("a^", "ends with '^'"),
    ("a -", "ends with '-'"),
    ("*a", "starts with '*'"),
    ("a + * 2", "'+' is directly followed by '*'"),
    ("a*/2", "'*' is directly followed by '/'"),
    ("(a +)", "'+' is followed by ')'"),
    ("(/a)", "'/' follows '('"),
    # brackets
    (" (a/2 - 1", "the first '(' is never closed: add a ')'"),
    ("(a)*(a", "the second '(' is never closed"),
    ("sin(a", "the first '(' is never closed"),
    ("a/2)", "the first ')' has no matching opening bracket"),
    (")a(", "the first ')' has no matching"),
    ("((a)", "never closed"),
    ("[a, 1)", "the first '[' is closed by ')': use ']'"),
    # products, numbers, words
    ("2a", "a '*' is missing between a number and 'a': write products with *"),
    ("3 a²", "a '*' is missing between a number and 'a²'"),
    ("a b²", "'a b²' is a product without its '*': write 'a*b²'"),
    ("a x", "write 'a*x'"),
    ("1.2.3", "a number has more than one decimal point"),
    ("a if a", "'if' is a word of Python"),
    ("a: 1", "the character ':' has no place"),
    # other
    ("x = 1", "equation"),
    ("a $ 2", "the character '$'"),
    ("a,,1", "a value is missing"),
])
def test_says_what_is_wrong(text: str, says: str) -> None:
    with pytest.raises(FormulaError) as err:
        parse(text, GRAMMAR, sequence=True)
    assert says in str(err.value)
    assert not str(err.value).startswith("this is not a formula")  # not the general advice


def test_messages_never_repeat_a_number_of_the_text() -> None:
    for text in ["(1 + 2", "2a", "3 a²", "1.5)", "[7, 8)", "9 +", "1.2.3 + 4"]:
        assert not any(c in "0123456789" for c in describe(text)), text


def test_general_advice_only_when_nothing_specific_is_found() -> None:
    assert describe("a^²").startswith("this is not a formula: write it with numbers")


@given(st.text(alphabet="a2+-*/^()[], .=$", max_size=12))
@example("")
@example("(" * 12)
@example(")" * 12)
@example("+" * 12)
def test_every_refusal_is_one_sentence_and_never_a_crash(text: str) -> None:
    try:
        parse(text, GRAMMAR, sequence=True)
    except FormulaError as exc:
        assert str(exc) and "\n" not in str(exc)


def test_exercise_5_9_trailing_plus_is_named_not_the_advice_about_stars() -> None:
    r = check.exercise_5_9_a_eta("a/2 - a^3/8 +")
    assert r.status == "unreadable"
    assert "ends with '+'" in r.message and "**" not in r.message


def test_a_eta_hint_is_about_the_formula_not_its_zeros() -> None:
    for checker, wrong in [(check.exercise_5_9_a_eta, "a/2 - a**3/4"),
                           (check.exercise_5_8_a_eta, "J0(a)"),
                           (check.exercise_5_10_a_eta, "a"),
                           (check.exercise_5_11_a_eta, "a")]:
        r = checker(wrong)
        assert r.status == "wrong"
        assert "zero" not in r.hint and "a_η = −(1/2π)∫" in r.hint
    assert "sin⁴τ" in check.exercise_5_9_a_eta("a/2 - a**3/4").hint
    # another f than the exercise's: no hint about the exercise's f
    other = check.exercise_5_9_a_eta("a", f="(1 - x**2)*v")
    assert other.status == "wrong" and "sin⁴τ" not in other.hint
    # the amplitude questions keep the zeros
    assert "zero of a_η" in check.exercise_5_9_amplitude(1.0).hint
