"""Judge formulas and functions: exactly for a formula reference, at sample points otherwise."""

from __future__ import annotations

import signal
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import sympy as sp

from oscillators.teaching.check._answers import as_formula, read_number
from oscillators.teaching.check._evaluation import evaluate_at, same_function
from oscillators.teaching.check._judge import guarded
from oscillators.teaching.check._result import CheckResult, Unreadable, correct_result, wrong_result

__all__ = []

CALL_TIME_LIMIT = 2.0  # seconds allowed for all the calls of a student's callable


class _TimeUp(BaseException):
    """Raised by the alarm inside a student's callable that ran too long."""


def call_limited(function: Callable[[float], Any], points: Sequence[float],
                 seconds: float = CALL_TIME_LIMIT) -> list[Any]:
    """Call a student's ``function`` at ``points`` within ``seconds`` in all.

    On the main thread of a Unix process (a notebook kernel) the time limit is an interval
    timer (``signal.setitimer``): its signal interrupts even an endless pure-Python loop, and
    the loop does not keep running afterwards, which a watchdog thread could not achieve (a
    Python thread cannot be stopped). Elsewhere (other threads, Windows) the calls run in a
    daemon thread that is abandoned after the timeout. A process would isolate better but
    cannot receive a lambda defined in a notebook (it cannot be pickled) and costs far more
    than the limit. A timer the caller had set (a test's own time limit) is restored with
    what is left of it. Every exception except :class:`KeyboardInterrupt`, including
    ``SystemExit``, becomes an unreadable answer.

    Raises
    ------
    Unreadable
        If the calls do not finish in time or raise.
    """
    late = Unreadable(f"it did not finish within {seconds:g} s")
    use_alarm = (hasattr(signal, "setitimer")
                 and threading.current_thread() is threading.main_thread())
    if use_alarm:
        def _ring(signum: int, frame: Any) -> None:
            raise _TimeUp

        previous = signal.signal(signal.SIGALRM, _ring)
        outer, _ = signal.getitimer(signal.ITIMER_REAL)  # a caller's own time limit, if any
        started = time.monotonic()
        signal.setitimer(signal.ITIMER_REAL, seconds)
        try:
            return [function(float(p)) for p in points]
        except _TimeUp:
            raise late from None
        except KeyboardInterrupt:
            raise
        except BaseException as exc:  # a student's SystemExit must not escape
            raise Unreadable(f"it raised {type(exc).__name__}") from None
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
            if outer:  # the caller's timer goes on with what is left of it
                signal.setitimer(signal.ITIMER_REAL,
                                 max(outer - (time.monotonic() - started), 1e-6))
    box: dict[str, Any] = {}

    def _run() -> None:
        try:
            box["values"] = [function(float(p)) for p in points]
        except BaseException as exc:  # reported below
            box["error"] = exc

    worker = threading.Thread(target=_run, daemon=True)
    worker.start()
    worker.join(seconds)
    if worker.is_alive():
        raise late
    if "error" in box:
        if isinstance(box["error"], KeyboardInterrupt):
            raise box["error"]
        raise Unreadable(f"it raised {type(box['error']).__name__}")
    return box["values"]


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
    if isinstance(answer, sp.Lambda):
        if len(answer.variables) != 1:
            raise Unreadable(f"the Lambda takes {len(answer.variables)} arguments; give a "
                             "function of one variable")
        answer = answer.expr.xreplace({answer.variables[0]: symbol})
    if callable(answer) and not isinstance(answer, sp.Basic):
        got = np.array([read_number(v) for v in call_limited(answer, points)])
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
