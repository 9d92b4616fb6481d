"""Judge numbers and lists of numbers, and turn unreadable answers into a verdict."""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from typing import Any

from oscillators.teaching.check._answers import _read_number, _read_sequence
from oscillators.teaching.check._result import (
    _NO_ANSWER,
    CheckResult,
    _correct,
    _no_answer,
    _tol_text,
    _Unreadable,
    _unreadable,
    _wrong,
)

__all__ = []

def _close(value: float, target: float, rtol: float, atol: float = 0.0) -> bool:
    return abs(value - target) <= max(rtol * abs(target), atol)


def _guarded(judge: Callable[..., CheckResult]) -> Callable[..., CheckResult]:
    """Turn every problem with reading an answer into an 'unreadable' result."""

    @functools.wraps(judge)
    def run(answer: Any, *args: Any, fmt: str, **kwargs: Any) -> CheckResult:
        if _no_answer(answer):
            return _NO_ANSWER
        try:
            return judge(answer, *args, **kwargs)
        except _Unreadable as exc:
            return _unreadable(str(exc), fmt)
        except RecursionError:
            return _unreadable("the expression is too deeply nested", fmt)
        except Exception as exc:  # an answer must never crash the checker
            return _unreadable(f"it raised {type(exc).__name__} when it was evaluated", fmt)

    return run


Trap = tuple[float, str]


@_guarded
def _number(
    answer: Any,
    reference: float,
    *,
    rtol: float,
    hint: str,
    atol: float = 0.0,
    traps: Sequence[Trap] = (),
) -> CheckResult:
    value = _read_number(answer)
    if _close(value, reference, rtol, atol):
        return _correct(f"Correct: {value:.8g} agrees with the computed reference within a "
                        f"relative tolerance of {_tol_text(rtol)}.")
    for trap, trap_hint in traps:
        if math.isfinite(trap) and _close(value, trap, rtol, atol):
            return _wrong(trap_hint)
    if reference != 0 and _close(-value, reference, rtol, atol):
        return _wrong("Check the sign of your answer. " + hint)
    if reference != 0 and abs(value - reference) <= 0.01 * abs(reference):
        return _wrong(
            "You are within one percent, but not within the tolerance: keep more "
            "significant digits (and, for a numerical result, tighten the accuracy).",
            f"Not correct to a relative tolerance of {_tol_text(rtol)}.",
        )
    return _wrong(hint, f"Not correct (relative tolerance {_tol_text(rtol)}).")


@_guarded
def _integer(answer: Any, reference: int, *, hint: str) -> CheckResult:
    value = _read_number(answer)
    if value != round(value):
        raise _Unreadable("give a whole number")
    if round(value) == reference:
        return _correct(f"Correct: {round(value)}.")
    return _wrong(hint)


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
             "ninth", "tenth", "eleventh", "twelfth")


@_guarded
def _sequence(
    answer: Any,
    reference: Sequence[float],
    *,
    rtol: float,
    hint: str,
    lead_optional: bool = True,
    tail_hint: str = "",
) -> CheckResult:
    values = _read_sequence(answer)
    ref = [float(r) for r in reference]
    scale = max([abs(r) for r in ref] + [1e-300])
    atol = rtol * scale
    candidates = [ref, ref[1:]] if lead_optional and len(ref) > 1 else [ref]
    for cand in candidates:
        if len(values) == len(cand) and all(
            _close(v, r, rtol, atol) for v, r in zip(values, cand, strict=True)
        ):
            return _correct(f"Correct: all {len(values)} values agree within a tolerance of "
                            f"{_tol_text(rtol)} (relative to the largest).")
    if tail_hint:
        for cand in candidates:
            short = cand[:-1]
            if short and len(values) == len(short) and all(
                _close(v, r, rtol, atol) for v, r in zip(values, short, strict=True)
            ):
                return _wrong(tail_hint)
    best = max(candidates, key=lambda c: _matching_prefix(values, c, rtol, atol))
    k = _matching_prefix(values, best, rtol, atol)
    if k == len(values) or k == len(best):
        return _wrong("The values you give are right as far as they go, but the number of "
                      "entries does not match. " + hint)
    where = f"the {_ORDINALS[k]} value" if k < len(_ORDINALS) else "a later value"
    before = "" if k == 0 else " (the ones before it are right)"
    return _wrong(f"Check {where} of your list{before}. " + hint)


def _matching_prefix(values: Sequence[float], ref: Sequence[float], rtol: float,
                     atol: float) -> int:
    k = 0
    for v, r in zip(values, ref, strict=False):
        if not _close(v, r, rtol, atol):
            break
        k += 1
    return k


@_guarded
def _unordered(answer: Any, reference: Sequence[float], *, rtol: float, hint: str) -> CheckResult:
    values = sorted(_read_sequence(answer))
    ref = sorted(float(r) for r in reference)
    atol = rtol * max(abs(r) for r in ref)
    if len(values) == len(ref) and all(
        _close(v, r, rtol, atol) for v, r in zip(values, ref, strict=True)
    ):
        return _correct(f"Correct: the {len(values)} values agree within a tolerance of "
                        f"{_tol_text(rtol)} (in any order).")
    if len(values) != len(ref):
        return _wrong("The number of values does not match. " + hint)
    right = sum(any(_close(v, r, rtol, atol) for r in ref) for v in values)
    if right:
        return _wrong("Some of your values are right, but not all. " + hint)
    return _wrong(hint)
