"""Bad answers to the checkers (issue #19): endless or exiting callables, huge numbers,
equations, series-less formulas and SymPy Lambdas."""

from __future__ import annotations

import sys
import time

import sympy as sp

import oscillators as osc


def _endless(a: float) -> float:
    while True:
        pass


def _exits(a: float) -> float:
    sys.exit(3)


def test_endless_callable_is_unreadable_in_bounded_time() -> None:
    start = time.monotonic()
    r = osc.check.exercise_5_9_a_eta(_endless)
    assert time.monotonic() - start < 5
    assert r.status == "unreadable"
    assert "did not finish within" in r.message


def test_systemexit_in_callable_is_caught() -> None:
    r = osc.check.exercise_5_9_a_eta(_exits)
    assert r.status == "unreadable"
    assert "it raised SystemExit" in r.message


def test_correct_callable_still_correct() -> None:
    assert osc.check.exercise_5_9_a_eta(lambda a: a * (4 - a**2) / 8).correct


def test_huge_integer_is_too_large() -> None:
    r = osc.check.exercise_5_3_period(10**400)
    assert r.status == "unreadable"
    assert "too large" in r.message
    assert "OverflowError" not in r.message


def test_equation_is_not_a_value() -> None:
    for check in (osc.check.exercise_5_3_period, osc.check.exercise_5_3_omega2):
        r = check(sp.Eq(1, 1))
        assert r.status == "unreadable"
        assert "not a value" in r.message
    r = osc.check.exercise_5_3_omega2(sp.Eq(sp.Symbol("a"), 1, evaluate=False))
    assert "equation is not a value" in r.message


def test_formula_without_series_is_unreadable() -> None:
    r = osc.check.exercise_5_2_period("2*pi*sin(1/eps)")
    assert r.status == "unreadable"
    assert "PoleError" not in r.message
    assert "power series" in r.message


def test_correct_lambda_is_read() -> None:
    a = sp.Symbol("a")
    assert osc.check.exercise_5_9_a_eta(sp.Lambda(a, a * (4 - a**2) / 8)).correct
    assert osc.check.exercise_5_9_a_eta(sp.Lambda(a, a * (4 - a**2) / 9)).status == "wrong"
