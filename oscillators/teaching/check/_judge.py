"""Judge numbers and lists of numbers, and turn unreadable answers into a verdict."""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from typing import Any

from oscillators.teaching.check._answers import read_number, read_sequence
from oscillators.teaching.check._result import (
    NO_ANSWER,
    CheckResult,
    Unreadable,
    correct_result,
    is_no_answer,
    tolerance_text,
    unreadable_result,
    wrong_result,
)

__all__ = []

def _close(value: float, target: float, rtol: float, atol: float = 0.0) -> bool:
    return abs(value - target) <= max(rtol * abs(target), atol)


def guarded(judge: Callable[..., CheckResult]) -> Callable[..., CheckResult]:
    """Turn every problem with reading an answer into an 'unreadable' result."""

    @functools.wraps(judge)
    def run(answer: Any, *args: Any, fmt: str, **kwargs: Any) -> CheckResult:
        if is_no_answer(answer):
            return NO_ANSWER
        try:
            return judge(answer, *args, **kwargs)
        except Unreadable as exc:
            return unreadable_result(str(exc), fmt)
        except RecursionError:
            return unreadable_result("the expression is too deeply nested", fmt)
        except KeyboardInterrupt:
            raise
        except BaseException as exc:  # an answer (even SystemExit) must never crash the checker
            return unreadable_result(f"it raised {type(exc).__name__} when it was evaluated", fmt)

    return run


Trap = tuple[float, str]


@guarded
def judge_number(
    answer: Any,
    reference: float,
    *,
    rtol: float,
    hint: str,
    atol: float = 0.0,
    traps: Sequence[Trap] = (),
) -> CheckResult:
    value = read_number(answer)
    if _close(value, reference, rtol, atol):
        return correct_result(f"Correct: {value:.8g} agrees with the computed reference within a "
                              f"relative tolerance of {tolerance_text(rtol)}.")
    for trap, trap_hint in traps:
        if math.isfinite(trap) and _close(value, trap, rtol, atol):
            return wrong_result(trap_hint)
    if reference != 0 and _close(-value, reference, rtol, atol):
        return wrong_result("Check the sign of your answer. " + hint)
    if reference != 0 and abs(value - reference) <= 0.01 * abs(reference):
        return wrong_result(
            "You are within one percent, but not within the tolerance: keep more "
            "significant digits (and, for a numerical result, tighten the accuracy).",
            f"Not correct to a relative tolerance of {tolerance_text(rtol)}.",
        )
    return wrong_result(hint, f"Not correct (relative tolerance {tolerance_text(rtol)}).")


@guarded
def judge_integer(answer: Any, reference: int, *, hint: str) -> CheckResult:
    value = read_number(answer)
    if value != round(value):
        raise Unreadable("give a whole number")
    if round(value) == reference:
        return correct_result(f"Correct: {round(value)}.")
    return wrong_result(hint)


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
             "ninth", "tenth", "eleventh", "twelfth")


@guarded
def judge_sequence(
    answer: Any,
    reference: Sequence[float],
    *,
    rtol: float,
    hint: str,
    lead_optional: bool = True,
    tail_hint: str = "",
) -> CheckResult:
    values = read_sequence(answer)
    ref = [float(r) for r in reference]
    scale = max([abs(r) for r in ref] + [1e-300])
    atol = rtol * scale
    candidates = [ref, ref[1:]] if lead_optional and len(ref) > 1 else [ref]
    for cand in candidates:
        if len(values) == len(cand) and all(
            _close(v, r, rtol, atol) for v, r in zip(values, cand, strict=True)
        ):
            return correct_result(f"Correct: all {len(values)} values agree within a tolerance of "
                                  f"{tolerance_text(rtol)} (relative to the largest).")
    if tail_hint:
        for cand in candidates:
            short = cand[:-1]
            if short and len(values) == len(short) and all(
                _close(v, r, rtol, atol) for v, r in zip(values, short, strict=True)
            ):
                return wrong_result(tail_hint)
    best = max(candidates, key=lambda c: _matching_prefix(values, c, rtol, atol))
    k = _matching_prefix(values, best, rtol, atol)
    if k == len(values) or k == len(best):
        return wrong_result("The values you give are right as far as they go, but the number of "
                            "entries does not match. " + hint)
    where = f"the {_ORDINALS[k]} value" if k < len(_ORDINALS) else "a later value"
    before = "" if k == 0 else " (the ones before it are right)"
    return wrong_result(f"Check {where} of your list{before}. " + hint)


def _matching_prefix(values: Sequence[float], ref: Sequence[float], rtol: float,
                     atol: float) -> int:
    k = 0
    for v, r in zip(values, ref, strict=False):
        if not _close(v, r, rtol, atol):
            break
        k += 1
    return k


@guarded
def judge_unordered(answer: Any, reference: Sequence[float], *, rtol: float,
                    hint: str) -> CheckResult:
    values = sorted(read_sequence(answer))
    ref = sorted(float(r) for r in reference)
    atol = rtol * max(abs(r) for r in ref)
    if len(values) == len(ref) and all(
        _close(v, r, rtol, atol) for v, r in zip(values, ref, strict=True)
    ):
        return correct_result(f"Correct: the {len(values)} values agree within a tolerance of "
                              f"{tolerance_text(rtol)} (in any order).")
    if len(values) != len(ref):
        return wrong_result("The number of values does not match. " + hint)
    right = sum(any(_close(v, r, rtol, atol) for r in ref) for v in values)
    if right:
        return wrong_result("Some of your values are right, but not all. " + hint)
    return wrong_result(hint)
