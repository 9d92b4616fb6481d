"""Judge formulas and functions: exactly for a formula reference, at sample points otherwise."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import sympy as sp

from oscillators.teaching.check._answers import as_formula, read_number
from oscillators.teaching.check._evaluation import evaluate_at, same_function
from oscillators.teaching.check._judge import guarded
from oscillators.teaching.check._result import CheckResult, Unreadable, correct_result, wrong_result

__all__ = []

@guarded
def judge_formula(
    answer: Any,
    reference: sp.Expr,
    *,
    names: Mapping[str, sp.Symbol],
    domains: Mapping[sp.Symbol, tuple[float, float]],
    hint: str,
    traps: Sequence[tuple[sp.Expr, str]] = (),
) -> CheckResult:
    expr = as_formula(answer, names)
    if same_function(expr, reference, domains):
        return correct_result(f"Correct: {sp.sstr(expr)} is identical to the computed reference "
                              "(checked exactly).")
    for trap, trap_hint in traps:
        if same_function(expr, trap, domains):
            return wrong_result(trap_hint)
    return wrong_result(hint)


@guarded
def judge_function(
    answer: Any,
    reference: Callable[[np.ndarray], np.ndarray] | sp.Expr,
    *,
    symbol: sp.Symbol,
    names: Mapping[str, sp.Symbol],
    domain: tuple[float, float],
    hint: str,
    up_to_constant: bool = False,
) -> CheckResult:
    """A function of one variable: a formula (exact comparison where the reference is a
    formula) or a callable (compared at sample points, relative tolerance 1e-8)."""
    points = np.linspace(domain[0], domain[1], 9)[1:-1] + 0.0123
    if isinstance(reference, sp.Expr):
        ref_vals = np.array([float(reference.evalf(30, subs={symbol: p})) for p in points])
    else:
        ref_vals = np.asarray(reference(points), float)
    if callable(answer) and not isinstance(answer, sp.Basic):
        got = np.array([read_number(answer(float(p))) for p in points])
        return _compare_values(got, ref_vals, 1e-8, hint, up_to_constant, "at sample points")
    expr = as_formula(answer, names)
    if isinstance(reference, sp.Expr) and not up_to_constant:
        if same_function(expr, reference, {symbol: domain}):
            return correct_result(f"Correct: {sp.sstr(expr)} is identical to the computed "
                                  "reference (checked exactly).")
        return wrong_result(hint)
    got = np.array([evaluate_at(expr, {symbol: sp.Float(p, 30)}).real for p in points])
    res = _compare_values(got, ref_vals, 1e-12, hint, up_to_constant, "exactly")
    if res.correct:
        return correct_result(f"Correct: {sp.sstr(expr)} matches the computed reference"
                              + (" up to an additive constant." if up_to_constant else "."))
    return res


def _compare_values(got: np.ndarray, ref: np.ndarray, rtol: float, hint: str,
                    up_to_constant: bool, how: str) -> CheckResult:
    if not np.all(np.isfinite(got)):
        raise Unreadable("the function gives non-finite values")
    diff = got - ref
    if up_to_constant:
        diff = diff - diff[0]
    if np.max(np.abs(diff)) <= rtol * max(1.0, float(np.max(np.abs(ref)))):
        extra = " up to an additive constant" if up_to_constant else ""
        return correct_result(f"Correct: your function agrees with the computed reference{extra} "
                              f"({how}).")
    return wrong_result(hint)
