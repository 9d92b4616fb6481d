"""Answer checkers for the exercises of the chapter (textbook Exercises 5.1–5.12).

Each checker takes a student's ``answer`` and the parameters of the exercise (defaults: the
textbook's values), computes the reference with the package, and returns a
:class:`CheckResult` with named fields ``correct``, ``message`` and ``hint`` (and
``status``: ``"correct"``, ``"wrong"``, ``"no answer"`` or ``"unreadable"``). Nothing is
stored: an instructor may pass other parameters, e.g.
``exercise_5_3_period(answer, eps=0.2, x0=0.8)``, and the reference follows.

Answers may be numbers, Python sequences of numbers, strings (formulas such as
``"-5*eps**2*a**2/12"`` or numeric expressions such as ``"3*pi/4"``), SymPy expressions,
or, where the answer is a function, callables. Typed text is read with a whitelist: its
Python syntax tree may contain only number literals, the names the question allows,
``+ - * / **`` (or ``^``) with moderate numeric exponents, and calls of a few mathematical
functions. The SymPy expression is then built node by node from that tree; no text is ever
passed to ``eval``, ``exec`` or ``sympify``. Anything else (attribute access, lambdas,
``__import__``, huge powers such as ``9**9**9``, text longer than 500 characters) gives
the status ``"unreadable"`` with a "could not read your answer" message; a checker never
raises because of an answer (bad *parameters* raise ``ValueError``).

Tolerances: numerical answers are compared with a relative tolerance stated in each
checker's docstring (keyword ``rtol``). Formulas are compared exactly: the difference of
the answer and the reference must vanish identically, which is decided by evaluating both
with 30-digit arithmetic at six pseudo-random points of the variables and requiring
agreement to 1e-15 (exact rational coefficients, so ``0.375`` equals ``3/8`` but ``0.37``
does not). A wrong answer gets a hint that never contains the reference.

:data:`QUESTIONS` lists, per exercise (``"5.1"`` … ``"5.12"``), the questions of the
student edition: a prompt, the checker and its parameters (see :mod:`oscillators.student`).

Examples
--------
>>> r = exercise_5_3_period(6.312)                # textbook Exercise 5.3, eps = 0.1, x0 = 1
>>> r.correct, r.status
(True, 'correct')
>>> r = exercise_5_3_period("__import__('os').system('ls')")
>>> r.status, r.message.startswith("Could not read your answer")
('unreadable', True)
>>> exercise_5_3_omega2("-5*eps**2*a**2/12").correct
True
>>> exercise_5_3_period(None).status
'no answer'
"""

from __future__ import annotations

import functools
import inspect
import math
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from . import _validate
from .formula import FormulaError, Grammar, exact_number, finite, parse, to_expression

__all__ = [
    "CHECKERS",
    "QUESTIONS",
    "CheckResult",
    "Question",
    "exercise_5_1_bifurcation_omega",
    "exercise_5_1_equilibrium_angle",
    "exercise_5_1_equilibrium_type",
    "exercise_5_1_potential",
    "exercise_5_2_omega",
    "exercise_5_2_omega2",
    "exercise_5_2_period",
    "exercise_5_3_energy",
    "exercise_5_3_omega1",
    "exercise_5_3_omega2",
    "exercise_5_3_period",
    "exercise_5_3_series_period",
    "exercise_5_3_turning_point",
    "exercise_5_3_x1",
    "exercise_5_4_critical_delta",
    "exercise_5_4_fixed_point_type",
    "exercise_5_4_saddle_eigenvalues",
    "exercise_5_5_energies",
    "exercise_5_5_half_vibrations",
    "exercise_5_5_sticky_half_width",
    "exercise_5_5_turning_points",
    "exercise_5_6_first_turning_angle",
    "exercise_5_6_turning_angles",
    "exercise_5_7_detachment_threshold",
    "exercise_5_7_fixed_point_angle",
    "exercise_5_7_fixed_point_type",
    "exercise_5_8_a_eta",
    "exercise_5_8_cycle_amplitudes",
    "exercise_5_8_unstable_amplitude",
    "exercise_5_9_a_eta",
    "exercise_5_9_amplitude",
    "exercise_5_10_a_eta",
    "exercise_5_10_amplitude",
    "exercise_5_10_period",
    "exercise_5_11_a_eta",
    "exercise_5_11_amplitude",
    "exercise_5_12_amplitude",
    "exercise_5_12_folds",
    "exercise_5_12_landings",
    "exercise_5_12_numerical_period",
    "exercise_5_12_period_coefficient",
    "read_formula",
]


# =======================================================================================
# The result object
# =======================================================================================
@dataclass(frozen=True)
class CheckResult:
    """The verdict on one answer.

    Attributes
    ----------
    correct : bool
        True when the answer matches the reference within the stated tolerance.
    message : str
        What was found (for a wrong answer it never contains the reference).
    hint : str
        A pointer for a wrong or unreadable answer (never the answer itself); empty when
        correct.
    status : str
        ``"correct"``, ``"wrong"``, ``"no answer"`` (``None``/``...``) or ``"unreadable"``.

    Examples
    --------
    >>> r = CheckResult(False, "Not correct.", "Look at the energy.", "wrong")
    >>> print(r)
    ✗ Not correct.
    Hint: Look at the energy.
    >>> bool(r)
    False
    """

    correct: bool
    message: str
    hint: str = ""
    status: str = "wrong"

    def __bool__(self) -> bool:
        return self.correct

    def __str__(self) -> str:
        mark = {"correct": "✓ ", "wrong": "✗ "}.get(self.status, "")
        text = mark + self.message
        return text + (f"\nHint: {self.hint}" if self.hint else "")


class _Unreadable(Exception):
    """The answer could not be read (the text says why)."""


def _correct(message: str) -> CheckResult:
    return CheckResult(True, message, "", "correct")


def _wrong(hint: str, message: str = "Not correct.") -> CheckResult:
    return CheckResult(False, message, hint, "wrong")


def _unreadable(reason: str, hint: str) -> CheckResult:
    return CheckResult(False, f"Could not read your answer: {reason}.", hint, "unreadable")


_NO_ANSWER = CheckResult(
    False,
    "No answer yet: replace None by your answer in the cell above, run it, then run this "
    "cell again.",
    "",
    "no answer",
)


def _no_answer(answer: Any) -> bool:
    if answer is None or answer is Ellipsis:
        return True
    return isinstance(answer, str) and answer.strip() in ("", "...")


def _tol_text(rtol: float) -> str:
    """A tolerance in words-and-superscripts (no bare digits that could look like answers)."""
    exponent = math.log10(rtol)
    if abs(exponent - round(exponent)) < 1e-9:
        sup = str(round(exponent)).translate(str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))
        return f"10{sup}"
    return f"{rtol:.0e}"


# =======================================================================================
# Reading answers: a whitelist of syntax, SymPy built node by node
# =======================================================================================
_MAX_EXPONENT = 64  # largest Bessel order evaluated (the formula grammar's exponent limit)

EPS = sp.Symbol("epsilon", real=True)
A = sp.Symbol("a", positive=True)
TAU = sp.Symbol("tau", real=True)
THETA = sp.Symbol("theta", real=True)
DELTA = sp.Symbol("delta", positive=True)
_ALIASES: dict[sp.Symbol, tuple[str, ...]] = {
    EPS: ("eps", "epsilon", "ε", "varepsilon"),
    A: ("a",),
    TAU: ("tau", "τ", "t"),
    THETA: ("theta", "θ", "x"),
    DELTA: ("delta", "δ", "d"),
}


def _names(*symbols: sp.Symbol) -> dict[str, sp.Symbol]:
    return {alias: s for s in symbols for alias in _ALIASES[s]}


@contextmanager
def _reading() -> Iterator[None]:
    """Report the grammar's refusals as unreadable answers."""
    try:
        yield
    except FormulaError as exc:
        raise _Unreadable(str(exc)) from None


def _exact_constant(value: int | float) -> sp.Expr:
    with _reading():
        return exact_number(value)


def _parse_text(text: str, names: Mapping[str, sp.Expr], *, sequence: bool) -> Any:
    """Read typed text through the shared whitelist grammar (:mod:`oscillators.formula`)."""
    with _reading():
        return parse(text, Grammar(names=names), sequence=sequence)


def _finite(expr: sp.Expr) -> sp.Expr:
    with _reading():
        return finite(expr)


def read_formula(text: str, variables: Sequence[str] = ()) -> sp.Expr:
    """Read a typed formula through the whitelist (the parser behind every checker).

    Parameters
    ----------
    text : str
        The formula, e.g. ``"3*eps*a^2/8"``; ``^`` means power, decimals are exact.
    variables : sequence of str
        Canonical variable names allowed: any of ``"eps"``, ``"a"``, ``"tau"``,
        ``"theta"``, ``"delta"`` (each with its aliases, e.g. ``epsilon``, ``ε``).

    Raises
    ------
    ValueError
        If the text is not a whitelisted formula in these variables.

    Examples
    --------
    >>> read_formula("0.375*eps*a^2", ["eps", "a"])
    3*a**2*epsilon/8
    >>> read_formula("__import__('os')")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: could not read the formula: calling __import__() is not allowed ...
    """
    canon = {"eps": EPS, "a": A, "tau": TAU, "theta": THETA, "delta": DELTA}
    unknown = [v for v in variables if v not in canon]
    if unknown:
        raise ValueError(f"variables must be among {sorted(canon)}, got {unknown}")
    if not isinstance(text, str):
        raise ValueError(f"text must be a string, got {type(text).__name__}")
    try:
        return _parse_text(text, _names(*(canon[v] for v in variables)), sequence=False)
    except _Unreadable as exc:
        raise ValueError(f"could not read the formula: {exc}") from None


_NUMBER_FORMAT = (
    "Give a real number: a decimal, or an expression of numbers with + - * / ** and "
    "functions such as sqrt, log, cos or the constant pi."
)


def _read_number(answer: Any) -> float:
    if isinstance(answer, bool):
        raise _Unreadable("True/False is not a number")
    if isinstance(answer, str):
        expr = _parse_text(answer, {}, sequence=False)
    elif isinstance(answer, sp.Basic):
        if not isinstance(answer, sp.Expr) or answer.free_symbols:
            raise _Unreadable("the expression contains symbols; give a number")
        expr = answer
    elif isinstance(answer, (int, float, np.integer, np.floating, Fraction)):
        return _check_float(float(answer))
    elif isinstance(answer, np.ndarray) and answer.ndim == 0:
        return _read_number(answer.item())
    else:
        raise _Unreadable(f"a {type(answer).__name__} is not a number")
    try:
        value = _evaluate(expr, {})
    except (TypeError, ValueError, OverflowError, ZeroDivisionError):
        raise _Unreadable("this does not evaluate to a number") from None
    if abs(value.imag) > 1e-12 * max(1.0, abs(value.real)):
        raise _Unreadable("this is not a real number")
    return _check_float(value.real)


def _check_float(value: float) -> float:
    if not math.isfinite(value):
        raise _Unreadable("the number is not finite")
    return value


def _read_sequence(answer: Any) -> list[float]:
    if isinstance(answer, str):
        items = _parse_text(answer, {}, sequence=True)
        if not isinstance(items, list):
            items = [items]
    elif isinstance(answer, np.ndarray):
        if answer.ndim != 1:
            raise _Unreadable("give a flat list of numbers")
        items = list(answer)
    elif isinstance(answer, (list, tuple)):
        items = list(answer)
    else:
        raise _Unreadable("give a list of numbers, e.g. [x1, x2, x3]")
    if len(items) > 10_000:
        raise _Unreadable("the list is too long")
    return [_read_number(v) for v in items]


def _as_formula(answer: Any, names: Mapping[str, sp.Symbol]) -> sp.Expr:
    """A formula answer: text (whitelist), a SymPy expression (symbols matched by name) or
    a plain number."""
    if isinstance(answer, str):
        return _parse_text(answer, names, sequence=False)
    if isinstance(answer, bool):
        raise _Unreadable("True/False is not a formula")
    if isinstance(answer, Fraction):
        return sp.Rational(answer.numerator, answer.denominator)
    if isinstance(answer, (int, np.integer)):
        return _exact_constant(int(answer))
    if isinstance(answer, (float, np.floating)):
        return _exact_constant(float(answer))
    if isinstance(answer, sp.Expr):
        extra = sorted({s.name for s in answer.free_symbols} - set(names))
        if extra:
            allowed = ", ".join(sorted(names))
            raise _Unreadable(f"unknown name(s) {', '.join(extra)} (allowed names: {allowed})")
        if answer.atoms(sp.core.function.AppliedUndef):
            raise _Unreadable("the expression contains undefined functions")
        return _finite(answer.xreplace({s: names[s.name] for s in answer.free_symbols}))
    raise _Unreadable(f"a {type(answer).__name__} is not a formula; type it as a string")


# =======================================================================================
# Comparisons
# =======================================================================================
_RNG_POINTS = 6
_IDENTITY_RTOL = 1e-15


def _sample_points(domains: Mapping[sp.Symbol, tuple[float, float]]) -> list[dict]:
    rng = np.random.default_rng(20260508)
    return [
        {s: sp.Float(rng.uniform(lo, hi), 30) for s, (lo, hi) in domains.items()}
        for _ in range(_RNG_POINTS)
    ]


_EXP_LIKE = (sp.exp, sp.sinh, sp.cosh)
_PERIODIC = (sp.sin, sp.cos, sp.tan)
_MPMATH = {sp.sin: mpmath.sin, sp.cos: mpmath.cos, sp.tan: mpmath.tan, sp.exp: mpmath.exp,
           sp.log: mpmath.log, sp.asin: mpmath.asin, sp.acos: mpmath.acos, sp.atan: mpmath.atan,
           sp.sinh: mpmath.sinh, sp.cosh: mpmath.cosh, sp.tanh: mpmath.tanh, sp.Abs: abs}
_LARGEST_EXPONENT = 1e5  # e**(1e5): larger arguments of exp-like functions are refused
_LARGEST_PHASE = 1e30


def _too_large() -> _Unreadable:
    return _Unreadable("a value in the expression is too large to evaluate")


def _walk(e: sp.Expr, subs: Mapping[sp.Symbol, Any]) -> Any:
    """Evaluate with mpmath node by node, refusing arguments that would explode (an
    ``exp(exp(exp(100)))`` would otherwise never finish)."""
    if e in subs:
        return subs[e]
    if e.is_Number or e.is_NumberSymbol:
        return mpmath.mpmathify(e.evalf(30))
    if isinstance(e, sp.Add):
        return mpmath.fsum([_walk(t, subs) for t in e.args])
    if isinstance(e, sp.Mul):
        out = mpmath.mpf(1)
        for t in e.args:
            out = out * _walk(t, subs)
        return out
    if isinstance(e, sp.Pow):
        base, exponent = _walk(e.base, subs), _walk(e.exp, subs)
        if base == 0:
            if mpmath.re(exponent) <= 0:
                raise ZeroDivisionError("0 to a non-positive power")
            return mpmath.mpf(0)
        if abs(exponent) * (abs(mpmath.log(base)) + 1) > _LARGEST_EXPONENT:
            raise _too_large()
        return mpmath.power(base, exponent)
    if e.func is sp.besselj:
        order, z = (_walk(t, subs) for t in e.args)
        if abs(z) > 1e6 or abs(order) > _MAX_EXPONENT:
            raise _too_large()
        return mpmath.besselj(order, z)
    if e.func in _MPMATH and len(e.args) == 1:
        arg = _walk(e.args[0], subs)
        if e.func in _EXP_LIKE and abs(mpmath.re(arg)) > _LARGEST_EXPONENT:
            raise _too_large()
        if e.func in _PERIODIC and abs(arg) > _LARGEST_PHASE:
            raise _too_large()
        return _MPMATH[e.func](arg)
    # anything else can only come from a SymPy object the student built in Python
    return mpmath.mpmathify(complex(e.evalf(30, subs=dict(subs))))


def _evaluate(expr: sp.Expr, point: Mapping[sp.Symbol, Any]) -> complex:
    with mpmath.workdps(30):
        return complex(_walk(expr, {s: mpmath.mpf(str(v)) for s, v in point.items()}))


def _same_function(
    answer: sp.Expr, reference: sp.Expr, domains: Mapping[sp.Symbol, tuple[float, float]]
) -> bool:
    """Identity test at random points with 30-digit arithmetic (agreement to 1e-15)."""
    for point in _sample_points(domains):
        ref = _evaluate(reference, point)
        try:
            got = _evaluate(answer, point)
        except (TypeError, ValueError, OverflowError, ZeroDivisionError):
            return False
        if not (math.isfinite(got.real) and math.isfinite(got.imag)):
            return False
        if abs(got - ref) > _IDENTITY_RTOL * max(1.0, abs(ref)):
            return False
    return True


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


@_guarded
def _formula(
    answer: Any,
    reference: sp.Expr,
    *,
    names: Mapping[str, sp.Symbol],
    domains: Mapping[sp.Symbol, tuple[float, float]],
    hint: str,
    traps: Sequence[tuple[sp.Expr, str]] = (),
) -> CheckResult:
    expr = _as_formula(answer, names)
    if _same_function(expr, reference, domains):
        return _correct(f"Correct: {sp.sstr(expr)} is identical to the computed reference "
                        "(checked exactly).")
    for trap, trap_hint in traps:
        if _same_function(expr, trap, domains):
            return _wrong(trap_hint)
    return _wrong(hint)


KIND_VOCABULARY = (
    "Name the type in words: node, focus (spiral), saddle or centre, with 'stable' or "
    "'unstable' for nodes and foci."
)


def _read_kind(answer: Any) -> str:
    if not isinstance(answer, str) or len(answer) > 100:
        raise _Unreadable("give the type as a short text")
    text = re.sub(r"[^a-z ]", " ", answer.lower())
    words = [w for w in text.split() if w not in ("a", "an", "the", "point", "fixed", "is",
                                                  "asymptotically", "linearly", "equilibrium")]
    swap = {"center": "centre", "spiral": "focus",
            "attracting": "stable", "repelling": "unstable", "repulsive": "unstable"}
    words = [swap.get(w, w) for w in words]
    if words in (["stable"], ["unstable"]) or not words:
        raise _Unreadable("say which kind of fixed point it is")
    text = " ".join(words)
    if text in ("saddle", "centre", "degenerate"):
        return text
    if text in ("node", "focus"):
        return text  # stability missing: judged as wrong with a hint
    if text in ("stable node", "unstable node", "stable focus", "unstable focus"):
        return text
    if text in ("stable nodal", "unstable nodal"):
        return text.replace("nodal", "node")
    raise _Unreadable("this is not a type of fixed point")


@_guarded
def _kind(answer: Any, reference: str, *, hint: str) -> CheckResult:
    kind = _read_kind(answer)
    if kind == reference:
        return _correct(f"Correct: {kind}.")
    if kind in ("node", "focus"):
        return _wrong("Say also whether it is stable or unstable. " + hint)
    return _wrong(hint)


@_guarded
def _function(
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
        got = np.array([_read_number(answer(float(p))) for p in points])
        return _compare_values(got, ref_vals, 1e-8, hint, up_to_constant, "at sample points")
    expr = _as_formula(answer, names)
    if isinstance(reference, sp.Expr) and not up_to_constant:
        if _same_function(expr, reference, {symbol: domain}):
            return _correct(f"Correct: {sp.sstr(expr)} is identical to the computed reference "
                            "(checked exactly).")
        return _wrong(hint)
    got = np.array([_evaluate(expr, {symbol: sp.Float(p, 30)}).real for p in points])
    res = _compare_values(got, ref_vals, 1e-12, hint, up_to_constant, "exactly")
    if res.correct:
        return _correct(f"Correct: {sp.sstr(expr)} matches the computed reference"
                        + (" up to an additive constant." if up_to_constant else "."))
    return res


def _compare_values(got: np.ndarray, ref: np.ndarray, rtol: float, hint: str,
                    up_to_constant: bool, how: str) -> CheckResult:
    if not np.all(np.isfinite(got)):
        raise _Unreadable("the function gives non-finite values")
    diff = got - ref
    if up_to_constant:
        diff = diff - diff[0]
    if np.max(np.abs(diff)) <= rtol * max(1.0, float(np.max(np.abs(ref)))):
        extra = " up to an additive constant" if up_to_constant else ""
        return _correct(f"Correct: your function agrees with the computed reference{extra} "
                        f"({how}).")
    return _wrong(hint)


# =======================================================================================
# Parameter validation
# =======================================================================================
def _finite_param(name: str, value: Any) -> float:
    if isinstance(value, bool):  # True is not a parameter value
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    return _validate.finite(name, value)


def _positive_param(name: str, value: Any) -> float:
    return _validate.positive(name, _finite_param(name, value))


def _rtol(rtol: Any) -> float:
    out = _finite_param("rtol", rtol)
    if not 0 < out < 1:
        raise ValueError(f"rtol must lie in (0, 1), got {rtol!r}")
    return out


def _int_param(name: str, value: Any, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
    return int(value)


def _text_param(name: str, value: Any) -> str:
    if not isinstance(value, (str, sp.Basic)):
        raise ValueError(f"{name} must be a formula string or a SymPy expression, got {value!r}")
    return value if isinstance(value, str) else sp.sstr(value)


# =======================================================================================
# Exercise 5.1 — bead on a rotating hoop
# =======================================================================================
@functools.lru_cache(maxsize=64)
def _hoop_points(omega: float) -> tuple[tuple[float, str], ...]:
    from .models import rotating_hoop
    from .stability import fixed_points

    pts = fixed_points(rotating_hoop(omega), (-4.0, 4.0), n=4001)
    return tuple((p.x, p.kind) for p in pts if abs(p.x) <= math.pi + 1e-9)


def _hoop_angle(omega: float) -> float:
    if omega <= 1:
        raise ValueError(f"omega must be > 1 for an off-axis equilibrium, got {omega!r}")
    inside = [x for x, _ in _hoop_points(omega) if 1e-7 < x < math.pi - 1e-7]
    if not inside:
        raise ValueError(f"omega = {omega!r} is too close to 1: no resolvable off-axis point")
    return inside[0]


def exercise_5_1_equilibrium_angle(answer: Any, omega: float = 2.0, *,
                                   rtol: float = 1e-4) -> CheckResult:
    """The off-axis equilibrium angle ``theta_0 > 0`` (radians) of the hoop, ``omega > 1``.

    The reference is the fixed point of ``osc.rotating_hoop(omega)`` in ``(0, pi)``, found
    by :func:`oscillators.stability.fixed_points`. (The textbook prints ``arccos(1/omega)``,
    an erratum; an answer equal to it gets a hint saying so.) Relative tolerance ``rtol``
    (default 1e-4).

    Examples
    --------
    >>> import math
    >>> exercise_5_1_equilibrium_angle(math.acos(1 / 4)).correct
    True
    >>> exercise_5_1_equilibrium_angle(math.acos(1 / 2)).hint[:24]
    'That is the textbook’s p'
    """
    omega, rtol = _positive_param("omega", omega), _rtol(rtol)
    ref = _hoop_angle(omega)
    traps = [
        (math.acos(1 / omega), "That is the textbook’s printed value, which is an erratum: "
                               "set the derivative of the modified potential to zero again and "
                               "solve for cos θ yourself."),
        (math.degrees(ref), "Give the angle in radians, not degrees."),
    ]
    hint = ("Equilibria are the zeros of the angular acceleration (or of the derivative of "
            "the modified potential Ũ); factor out sin θ and solve what remains for cos θ.")
    return _number(answer, ref, rtol=rtol, hint=hint, traps=traps, fmt=_NUMBER_FORMAT)


def exercise_5_1_bifurcation_omega(answer: Any, *, rtol: float = 1e-4) -> CheckResult:
    """The spin rate ``omega`` at which the off-axis equilibria appear (the bifurcation).

    Computed as the ``omega`` where the stiffness ``df/dtheta`` of
    ``osc.rotating_hoop(omega)`` at ``theta = 0`` changes sign (``brentq`` on the Jacobian
    of :func:`oscillators.stability.jacobian_at`). Relative tolerance ``rtol`` (1e-4).

    Examples
    --------
    >>> exercise_5_1_bifurcation_omega("1").correct, exercise_5_1_bifurcation_omega(2).correct
    (True, False)
    """
    rtol = _rtol(rtol)
    ref = _hoop_bifurcation()
    hint = ("Look at the bottom θ = 0: for which ω does it stop being a minimum of the "
            "modified potential (where does the second derivative of Ũ change sign)?")
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


@functools.lru_cache(maxsize=1)
def _hoop_bifurcation() -> float:
    from scipy.optimize import brentq

    from .models import rotating_hoop
    from .stability import jacobian_at

    return float(brentq(lambda w: jacobian_at(rotating_hoop(w), 0.0)[1, 0], 0.05, 20.0,
                        xtol=1e-14))


def exercise_5_1_equilibrium_type(answer: Any, omega: float = 2.0,
                                  theta: float | str = 0.0) -> CheckResult:
    """The type of the equilibrium ``theta`` of the hoop ("saddle", "centre", ...).

    ``theta`` is an equilibrium angle (``0``, ``pi``) or ``"off-axis"`` for ``theta_0``.
    The reference is :func:`oscillators.stability.linearise` of
    ``osc.rotating_hoop(omega)``; answers are compared as words ("center" and "centre",
    "spiral" and "focus" are the same).

    Examples
    --------
    >>> exercise_5_1_equilibrium_type("saddle point").correct
    True
    >>> exercise_5_1_equilibrium_type("center", theta="off-axis").correct
    True
    """
    from .models import rotating_hoop
    from .stability import linearise

    omega = _finite_param("omega", omega)
    if omega < 0:
        raise ValueError(f"omega must be >= 0, got {omega!r}")
    if theta == "off-axis":
        th = _hoop_angle(omega)
    else:
        th = _finite_param("theta", theta)
        system = rotating_hoop(omega)
        if abs(float(system.accel(th, 0.0))) > 1e-9:
            raise ValueError(f"theta = {theta!r} is not an equilibrium of the hoop for "
                             f"omega = {omega!r} (use 0, pi or 'off-axis')")
    ref = linearise(rotating_hoop(omega), th).kind
    hint = ("Linearise about the equilibrium: the sign of the stiffness, the second derivative "
            "of Ũ there, decides the type in a conservative system.")
    return _kind(answer, ref, hint=hint, fmt=KIND_VOCABULARY)


def exercise_5_1_potential(answer: Any, omega: float = 2.0) -> CheckResult:
    """The modified potential ``Ũ(theta)`` of the hoop, up to an additive constant.

    ``answer`` is a formula in ``theta`` (the name ``omega`` is replaced by its value) or a
    callable ``U(theta)``. The reference is ``osc.rotating_hoop(omega).potential``; a
    formula is compared exactly (to 1e-12 at sample angles), a callable to 1e-8.

    Examples
    --------
    >>> exercise_5_1_potential("-cos(theta) + omega**2/4*cos(2*theta) + 7").correct
    True
    >>> exercise_5_1_potential("-cos(theta)").correct
    False
    """
    from .models import rotating_hoop

    omega = _finite_param("omega", omega)
    if omega < 0:
        raise ValueError(f"omega must be >= 0, got {omega!r}")
    system = rotating_hoop(omega)
    names = {**_names(THETA), "omega": _exact_constant(omega), "ω": _exact_constant(omega)}
    hint = ("Write the kinetic energy relative to the rotating hoop and move the term of the "
            "spin (the centrifugal energy) to the potential side; measure θ from the bottom.")
    return _function(answer, system.potential, symbol=THETA, names=names,
                     domain=(-3.0, 3.0), hint=hint, up_to_constant=True,
                     fmt="Give a formula in theta, e.g. \"cos(theta) - sin(theta)**2\".")


# =======================================================================================
# Exercises 5.2 and 5.3 — Lindstedt–Poincaré series
# =======================================================================================
_SERIES_NAMES = _names(EPS, A)
_SERIES_DOMAINS = {EPS: (0.02, 0.4), A: (0.3, 2.5)}
_SERIES_FORMAT = ("Give a formula in eps and a as a string, e.g. \"eps*a - eps**3/a\" "
                  "(products with *, powers with ** or ^).")


@functools.lru_cache(maxsize=32)
def _lindstedt(g: str, order: int) -> Any:
    from .lindstedt import lindstedt

    return lindstedt(g, order)


def _series(g: Any, order: int = 2) -> Any:
    return _lindstedt(_text_param("g", g), order)


def _canon(expr: sp.Expr) -> sp.Expr:
    """Re-express a package formula in this module's canonical symbols (matched by name)."""
    canon = {"epsilon": EPS, "eps": EPS, "a": A, "tau": TAU}
    return expr.xreplace({s: canon[s.name] for s in expr.free_symbols if s.name in canon})


_EPS_POWER = ("In the textbook's convention the k-th frequency correction carries the factor "
              "eps**k: include the power of ε.")


def exercise_5_2_omega2(answer: Any, g: str = "x**3") -> CheckResult:
    """The second frequency correction ``omega_2`` of ``x'' + x + eps*g(x) = 0`` (formula).

    Reference: ``osc.lindstedt(g, 2).omega_terms[2]`` (it contains ``eps**2``, as in the
    textbook). Compared exactly. The default ``g`` is Duffing's ``x**3`` (Exercise 5.2).

    Examples
    --------
    >>> exercise_5_2_omega2("-21/256*eps^2*a^4").correct
    True
    >>> exercise_5_2_omega2("-21/256*a^4").correct
    False
    """
    ref = _canon(_series(g).omega_terms[2])
    hint = ("Collect the resonant (cos τ) terms of the second-order equation, including the "
            "cross terms of ω₁ with x₁, and set their coefficient to zero.")
    traps = [(ref / EPS**2, _EPS_POWER)]
    return _formula(answer, ref, names=_SERIES_NAMES, domains=_SERIES_DOMAINS, hint=hint,
                    traps=traps, fmt=_SERIES_FORMAT)


def exercise_5_2_omega(answer: Any, g: str = "x**3") -> CheckResult:
    """The frequency ``omega = 1 + omega_1 + omega_2`` to second order (formula).

    Reference: ``osc.lindstedt(g, 2).omega``. Compared exactly.

    Examples
    --------
    >>> exercise_5_2_omega("1 + 3*eps*a**2/8 - 21*eps**2*a**4/256").correct
    True
    """
    ref = _canon(_series(g).omega)
    hint = "Add the first- and second-order corrections to the linear frequency."
    return _formula(answer, ref, names=_SERIES_NAMES, domains=_SERIES_DOMAINS, hint=hint,
                    fmt=_SERIES_FORMAT)


@_guarded
def _series_formula(answer: Any, reference: sp.Expr, order: int, hint: str) -> CheckResult:
    expr = _as_formula(answer, _SERIES_NAMES)
    if sp.count_ops(expr) > 200:
        raise _Unreadable("the formula is too long to expand")
    truncated = sp.series(expr, EPS, 0, order + 1).removeO()
    if _same_function(truncated, reference, _SERIES_DOMAINS):
        extra = "" if _same_function(expr, reference, _SERIES_DOMAINS) else (
            " (your expression also has terms beyond the order asked for; they were ignored)")
        return _correct(f"Correct to order eps**{order}: {sp.sstr(truncated)}{extra}.")
    return _wrong(hint)


def exercise_5_2_period(answer: Any, g: str = "x**3") -> CheckResult:
    """The period ``T`` through second order in ``eps`` (formula in ``eps``, ``a``).

    Reference: ``osc.lindstedt(g, 2).period``. The answer is expanded in ``eps`` to second
    order and then compared exactly, so ``2*pi/omega`` with the second-order ``omega`` is
    accepted as well as the expanded polynomial.

    Examples
    --------
    >>> exercise_5_2_period("2*pi*(1 - 3*eps*a^2/8 + 57*eps^2*a^4/256)").correct
    True
    >>> exercise_5_2_period("2*pi/(1 + 3*eps*a^2/8 - 21*eps^2*a^4/256)").correct
    True
    """
    ref = _canon(_series(g).period)
    hint = ("Expand 2π/ω with ω = 1 + ω₁ + ω₂ as a series in ε: the square of the "
            "first-order term contributes at second order too.")
    return _series_formula(answer, ref, 2, hint, fmt=_SERIES_FORMAT)


@functools.lru_cache(maxsize=64)
def _quadratic_orbit(eps: float, x0: float) -> tuple[float, float, float]:
    from .conservative import period, turning_points
    from .models import quadratic

    system = quadratic(eps)
    e0 = float(system.energy(x0, 0.0))
    x_m, x_M = turning_points(system, e0)
    other = x_m if abs(x_m - x0) > abs(x_M - x0) else x_M
    return e0, other, period(system, x0=x0)


def _quadratic_params(eps: Any, x0: Any) -> tuple[float, float]:
    eps, x0 = _finite_param("eps", eps), _positive_param("x0", x0)
    _quadratic_orbit(eps, x0)  # raises ValueError when the orbit is not closed
    return eps, x0


def exercise_5_3_energy(answer: Any, eps: float = 0.1, x0: float = 1.0, *,
                        rtol: float = 1e-3) -> CheckResult:
    """The energy ``E0`` of ``x'' + x + eps x^2 = 0`` released from rest at ``x0`` (> 0).

    Reference: ``osc.quadratic(eps).energy(x0, 0)``; relative tolerance ``rtol`` (1e-3).

    Examples
    --------
    >>> exercise_5_3_energy(0.533).correct, exercise_5_3_energy(0.5).correct
    (True, False)
    """
    eps, x0 = _quadratic_params(eps, x0)
    rtol = _rtol(rtol)
    ref = _quadratic_orbit(eps, x0)[0]
    hint = "At the release the mass is at rest: all the energy is potential energy U(x0)."
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


def exercise_5_3_turning_point(answer: Any, eps: float = 0.1, x0: float = 1.0, *,
                               rtol: float = 1e-4) -> CheckResult:
    """The other turning point ``x_m`` of the orbit released at ``x0`` (relative ``rtol``).

    Reference: :func:`oscillators.conservative.turning_points` of ``osc.quadratic(eps)``.

    Examples
    --------
    >>> exercise_5_3_turning_point(-1.0718).correct
    True
    """
    eps, x0 = _quadratic_params(eps, x0)
    rtol = _rtol(rtol)
    ref = _quadratic_orbit(eps, x0)[1]
    hint = ("Solve U(x) = E0 for the root on the other side of the centre; the release point "
            "is one root, so the cubic can be divided by (x − x0).")
    traps = [(x0, "That is the release point; the question asks for the turning point on the "
                  "other side.")]
    return _number(answer, ref, rtol=rtol, hint=hint, traps=traps, fmt=_NUMBER_FORMAT)


@functools.lru_cache(maxsize=64)
def _series_period_value(eps: float, x0: float) -> float:
    return float(_lindstedt("x**2", 2).period_at(eps, x0))


def exercise_5_3_period(answer: Any, eps: float = 0.1, x0: float = 1.0, *,
                        rtol: float = 1e-4) -> CheckResult:
    """The period by the quadrature of textbook Eq. (5.3) (relative ``rtol``, 1e-4).

    Reference: ``osc.period(osc.quadratic(eps), x0=x0)``. The tolerance is tight enough to
    tell the quadrature from the second-order series (which gets its own hint).

    Examples
    --------
    >>> exercise_5_3_period(6.312).correct, exercise_5_3_period(6.309).correct
    (True, False)
    """
    eps, x0 = _quadratic_params(eps, x0)
    rtol = _rtol(rtol)
    ref = _quadratic_orbit(eps, x0)[2]
    traps = [
        (_series_period_value(eps, x0), "That is close to the value of the perturbation series; "
                                         "the question asks for the quadrature of Eq. (5.3)."),
        (2 * math.pi, "That is the period of the linear oscillator; the nonlinearity changes it."),
    ]
    hint = ("Integrate dx / sqrt(2(E0 − U(x))) from the left to the right turning point and "
            "double it; the integrand is singular at both ends, so substitute or use a "
            "quadrature that copes with end-point singularities.")
    return _number(answer, ref, rtol=rtol, hint=hint, traps=traps, fmt=_NUMBER_FORMAT)


def exercise_5_3_omega1(answer: Any, g: str = "x**2") -> CheckResult:
    """The first frequency correction ``omega_1`` of ``x'' + x + eps*g(x) = 0`` (formula).

    Reference: ``osc.lindstedt(g, 1).omega_terms[1]``; compared exactly.

    Examples
    --------
    >>> exercise_5_3_omega1(0).correct, exercise_5_3_omega1("eps*a").correct
    (True, False)
    """
    ref = _canon(_lindstedt(_text_param("g", g), 1).omega_terms[1])
    hint = ("Write x0² with cos²τ = (1 + cos 2τ)/2 and look for a cos τ term in the "
            "first-order equation.")
    return _formula(answer, ref, names=_SERIES_NAMES, domains=_SERIES_DOMAINS, hint=hint,
                    fmt=_SERIES_FORMAT)


def exercise_5_3_x1(answer: Any, g: str = "x**2") -> CheckResult:
    """The first correction ``x_1(tau)`` (formula in ``eps``, ``a``, ``tau``; exact).

    Reference: ``osc.lindstedt(g, 2).x_terms[1]`` with ``x_1(0) = x_1'(0) = 0``.

    Examples
    --------
    >>> exercise_5_3_x1("eps*a**2/6*(-3 + 2*cos(tau) + cos(2*tau))").correct
    True
    """
    ref = _canon(_series(g).x_terms[1])
    names = _names(EPS, A, TAU)
    domains = {**_SERIES_DOMAINS, TAU: (0.1, 6.2)}
    hint = ("Solve x₁'' + x₁ = −ε x₀² with x₀ = a cos τ: a constant and a cos 2τ part, plus the "
            "free cos τ term fixed by x₁(0) = 0.")
    fmt = "Give a formula in eps, a and tau as a string, e.g. \"eps*a*cos(tau)**2\"."
    return _formula(answer, ref, names=names, domains=domains, hint=hint, fmt=fmt)


def exercise_5_3_omega2(answer: Any, g: str = "x**2") -> CheckResult:
    """The second frequency correction ``omega_2`` (formula in ``eps``, ``a``; exact).

    Reference: ``osc.lindstedt(g, 2).omega_terms[2]``.

    Examples
    --------
    >>> exercise_5_3_omega2("-5/12*eps^2*a^2").correct
    True
    """
    ref = _canon(_series(g).omega_terms[2])
    hint = ("Write −2ε x₀ x₁ as a sum of harmonics and remove the resonant cos τ term of the "
            "second-order equation.")
    return _formula(answer, ref, names=_SERIES_NAMES, domains=_SERIES_DOMAINS, hint=hint,
                    traps=[(ref / EPS**2, _EPS_POWER)], fmt=_SERIES_FORMAT)


def exercise_5_3_series_period(answer: Any, eps: float = 0.1, x0: float = 1.0, *,
                               rtol: float = 1e-4) -> CheckResult:
    """The period from the second-order series, ``2 pi / omega`` expanded (relative 1e-4).

    Reference: ``osc.lindstedt("x**2", 2).period_at(eps, x0)`` (the amplitude ``a`` of the
    series is the release point ``x0``).

    Examples
    --------
    >>> exercise_5_3_series_period(6.309).correct, exercise_5_3_series_period(6.312).correct
    (True, False)
    """
    eps, x0 = _quadratic_params(eps, x0)
    rtol = _rtol(rtol)
    ref = _series_period_value(eps, x0)
    traps = [(_quadratic_orbit(eps, x0)[2], "That is close to the quadrature value; the question "
                                            "asks for the value of the series.")]
    hint = "Insert the numbers into T = 2π/ω with the second-order ω, expanded in ε."
    return _number(answer, ref, rtol=rtol, hint=hint, traps=traps, fmt=_NUMBER_FORMAT)


# =======================================================================================
# Exercise 5.4 — damped pendulum
# =======================================================================================
def _pendulum_point(delta: float, n: int) -> Any:
    from .models import damped_pendulum
    from .stability import linearise

    return linearise(damped_pendulum(delta), n * math.pi)


def exercise_5_4_fixed_point_type(answer: Any, delta: float = 0.5, n: int = 0) -> CheckResult:
    """The type of the fixed point ``(n pi, 0)`` of ``phi'' + 2 delta phi' + sin phi = 0``.

    Reference: :func:`oscillators.stability.linearise` of ``osc.damped_pendulum(delta)``
    (``delta > 0``). Answers are words ("stable focus", "saddle", ...).

    Examples
    --------
    >>> exercise_5_4_fixed_point_type("stable focus").correct
    True
    >>> exercise_5_4_fixed_point_type("stable spiral", delta=2.0).correct
    False
    """
    delta = _positive_param("delta", delta)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"n must be an integer, got {n!r}")
    ref = _pendulum_point(delta, int(n)).kind
    hint = ("Linearise about the point, write the characteristic equation of the linear "
            "oscillator and look at the signs of its roots, and whether they are real.")
    return _kind(answer, ref, hint=hint, fmt=KIND_VOCABULARY)


def exercise_5_4_saddle_eigenvalues(answer: Any, delta: float = 0.5, *,
                                    rtol: float = 1e-4) -> CheckResult:
    """The two eigenvalues at the saddle ``(pi, 0)``, in any order.

    ``answer`` is two numbers (for the given ``delta``, relative ``rtol``) or two formulas
    in ``delta`` (checked against the package's eigenvalues at several ``delta``, to 1e-9).
    Reference: the eigenvalues of :func:`oscillators.stability.linearise` at ``pi``.

    Examples
    --------
    >>> import math
    >>> exercise_5_4_saddle_eigenvalues([-0.5 - math.sqrt(1.25), -0.5 + math.sqrt(1.25)]).correct
    True
    >>> exercise_5_4_saddle_eigenvalues(["-delta + sqrt(delta**2 + 1)",
    ...                                  "-delta - sqrt(delta**2 + 1)"]).correct
    True
    """
    delta = _positive_param("delta", delta)
    rtol = _rtol(rtol)
    hint = ("Put φ = π + u and linearise: sin(π + u) ≈ −u, which gives a characteristic "
            "equation with one positive and one negative root.")
    if isinstance(answer, (list, tuple)) and any(
        (isinstance(v, sp.Expr) and v.free_symbols)
        or (isinstance(v, str) and re.search(r"(?<![A-Za-z_])(delta|δ|d)(?![A-Za-z_0-9])", v))
        for v in answer
    ):
        return _eigen_formulas(answer, hint=hint, fmt=_EIGEN_FORMAT)
    ref = sorted(float(v.real) for v in _pendulum_point(delta, 1).eigenvalues)
    return _unordered(answer, ref, rtol=rtol, hint=hint, fmt=_EIGEN_FORMAT)


_EIGEN_FORMAT = ("Give the two eigenvalues as a list, [lambda1, lambda2]: numbers, or formula "
                 "strings in delta.")


@_guarded
def _eigen_formulas(answer: Any, *, hint: str) -> CheckResult:
    if len(answer) != 2:
        raise _Unreadable("give exactly two eigenvalues")
    exprs = [_as_formula(v, _names(DELTA)) for v in answer]
    for d in (0.3, 0.8, 1.7, 3.1):
        ref = sorted(float(v.real) for v in _pendulum_point(d, 1).eigenvalues)
        got = sorted(_evaluate(e, {DELTA: sp.Float(d, 30)}).real for e in exprs)
        if any(abs(g - r) > 1e-9 * max(1.0, abs(r)) for g, r in zip(got, ref, strict=True)):
            return _wrong(hint)
    return _correct("Correct: both formulas give the eigenvalues at the saddle for every δ "
                    "tested.")


@functools.lru_cache(maxsize=1)
def _critical_delta() -> float:
    from scipy.optimize import brentq

    from .models import damped_pendulum
    from .stability import jacobian_at

    def discriminant(d: float) -> float:
        j = jacobian_at(damped_pendulum(d), 0.0)
        return float(np.trace(j) ** 2 - 4 * np.linalg.det(j))

    return float(brentq(discriminant, 1e-3, 50.0, xtol=1e-14))


def exercise_5_4_critical_delta(answer: Any, *, rtol: float = 1e-4) -> CheckResult:
    """The damping ratio at which ``(0, 0)`` turns from a focus into a node.

    Reference: the zero of the discriminant ``tr^2 - 4 det`` of the Jacobian of
    ``osc.damped_pendulum(delta)`` at 0 (``brentq``). Relative tolerance ``rtol`` (1e-4).

    Examples
    --------
    >>> exercise_5_4_critical_delta(1.0).correct
    True
    """
    rtol = _rtol(rtol)
    hint = ("The linearisation at the bottom is a damped linear oscillator: when do the roots "
            "of its characteristic equation stop being complex?")
    return _number(answer, _critical_delta(), rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


# =======================================================================================
# Exercise 5.5 — braking zone (energy bookkeeping, independent of the simulation)
# =======================================================================================
@functools.lru_cache(maxsize=64)
def _braking_sequence(k: float, f: float, w: float, x0: float) -> tuple[float, ...]:
    """Rest points from ``x0``: outside ``|x| <= w`` the energy is conserved, inside it drops
    by ``f`` per unit of path; a rest point inside the zone with ``k|x| <= f`` is final."""
    xs = [x0]
    while not (abs(xs[-1]) <= w and k * abs(xs[-1]) <= f):
        if len(xs) > 100_000:
            raise ValueError("x0 is too large compared with the zone: more than 100000 swings")
        x = xs[-1]
        s = -1.0 if x > 0 else 1.0  # the spring pulls towards 0
        edges = sorted((b for b in (-w, w) if s * (b - x) > 1e-15 * w), key=lambda b: s * (b - x))
        p, kin = x, 0.0
        for q in [*edges, s * math.inf]:
            phi = 0.0 if math.isinf(q) or abs(0.5 * (p + q)) > w else f
            b = k * p * s + phi  # kinetic energy: kin - b*u - k*u^2/2 after a path u
            u = (-b + math.sqrt(max(0.0, b * b + 2 * k * kin))) / k
            if u <= s * (q - p):
                p = p + s * u
                break
            d = s * (q - p)
            kin, p = kin - b * d - 0.5 * k * d * d, q
        xs.append(0.0 if abs(p) < 1e-13 * max(1.0, abs(x0)) else p)
    return tuple(xs)


def _braking_params(k: Any, f: Any, half_width: Any, x0: Any) -> tuple[float, ...]:
    k, f = _positive_param("k", k), _positive_param("f", f)
    w, x0 = _positive_param("half_width", half_width), _finite_param("x0", x0)
    return k, f, w, x0


_BRAKE_HINT = ("Keep the books of the energy: outside the zone it is conserved, each passage "
               "through the zone costs the braking force times the path inside it, and a "
               "point of rest is where the energy equals the spring energy.")
_LIST_FORMAT = "Give a list of numbers, e.g. [x1, x2, x3] (decimals or expressions like sqrt(a))."


def exercise_5_5_turning_points(answer: Any, k: float = 2.0, f: float = 1.0,
                                half_width: float = 1.0, x0: float = -3.0, *,
                                rtol: float = 1e-3) -> CheckResult:
    """The points where the braking-zone oscillator comes to rest, up to the final rest.

    Energy bookkeeping (Exercise 5.5, units N and cm): spring ``k``, braking force ``f``
    only in ``|x| <= half_width``, release from rest at ``x0``. The list starts at ``x0``
    (which may be omitted) and ends at the position where the mass stays. Tolerance
    ``rtol`` relative to the largest ``|x|`` (1e-3).

    Examples
    --------
    >>> import math
    >>> exercise_5_5_turning_points([math.sqrt(7), -math.sqrt(5), math.sqrt(3), -1, 0]).correct
    True
    >>> exercise_5_5_turning_points("[-3, sqrt(7), -sqrt(5), sqrt(3), -1, 0]").correct
    True
    """
    k, f, w, x0 = _braking_params(k, f, half_width, x0)
    rtol = _rtol(rtol)
    ref = _braking_sequence(k, f, w, x0)
    tail = ("The point where the mass finally stays is also a point of rest: end your list "
            "with it.")
    return _sequence(answer, ref, rtol=rtol, hint=_BRAKE_HINT, tail_hint=tail, fmt=_LIST_FORMAT)


def exercise_5_5_energies(answer: Any, k: float = 2.0, f: float = 1.0,
                          half_width: float = 1.0, x0: float = -3.0, *,
                          rtol: float = 1e-3) -> CheckResult:
    """The energies ``k x_i^2 / 2`` at the points of rest (same list as the turning points).

    Examples
    --------
    >>> exercise_5_5_energies([9, 7, 5, 3, 1, 0]).correct
    True
    """
    k, f, w, x0 = _braking_params(k, f, half_width, x0)
    rtol = _rtol(rtol)
    ref = [0.5 * k * x * x for x in _braking_sequence(k, f, w, x0)]
    tail = "End the list with the energy at the point where the mass stays."
    return _sequence(answer, ref, rtol=rtol, hint=_BRAKE_HINT, tail_hint=tail, fmt=_LIST_FORMAT)


def exercise_5_5_half_vibrations(answer: Any, k: float = 2.0, f: float = 1.0,
                                 half_width: float = 1.0, x0: float = -3.0) -> CheckResult:
    """The number of half vibrations (swings between successive rests); exact integer.

    Examples
    --------
    >>> exercise_5_5_half_vibrations(5).correct, exercise_5_5_half_vibrations(4).correct
    (True, False)
    """
    k, f, w, x0 = _braking_params(k, f, half_width, x0)
    ref = len(_braking_sequence(k, f, w, x0)) - 1
    hint = ("Count the swings from one point of rest to the next, the last one ending where "
            "the mass stays. " + _BRAKE_HINT)
    return _integer(answer, ref, hint=hint, fmt="Give a whole number.")


def exercise_5_5_sticky_half_width(answer: Any, k: float = 2.0, f: float = 1.0,
                                   half_width: float = 1.0, *,
                                   rtol: float = 1e-3) -> CheckResult:
    """Half the width of the sticky zone: where a mass at rest is held by the brake.

    Reference: the largest ``|x|`` at which the rest test of the bookkeeping above holds
    (the brake can balance the spring and ``x`` lies in the zone). Relative ``rtol``.

    Examples
    --------
    >>> exercise_5_5_sticky_half_width(0.5).correct
    True
    """
    k, f, w, _ = _braking_params(k, f, half_width, 0.0)
    rtol = _rtol(rtol)
    ref = _sticky_edge(k, f, w)
    hint = ("A mass at rest stays at rest if the braking force can hold the spring force "
            "there, and only inside the zone where the brake acts.")
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


def _sticky_edge(k: float, f: float, w: float) -> float:
    from scipy.optimize import brentq

    def holds(x: float) -> float:  # > 0 while a rest at x is final
        return len(_braking_sequence(k, f, w, x)) == 1

    hi = 2 * max(w, f / k)
    return float(brentq(lambda x: 0.5 - holds(x), 0.0, hi, xtol=1e-14 * hi))


# =======================================================================================
# Exercise 5.6 — pendulum with quadratic damping
# =======================================================================================
@functools.lru_cache(maxsize=64)
def _turbulent_angles(c: float, phi0: float, n: int) -> tuple[float, ...]:
    from .nonsmooth import turbulent_turning_points

    seq = turbulent_turning_points(phi0, 2 * c, n=n, potential="pendulum")
    return tuple(float(x) for x in seq.turning_points)


def _turbulent_params(c: Any, phi0: Any) -> tuple[float, float]:
    c, phi0 = _positive_param("c", c), _finite_param("phi0", phi0)
    if not 0 < abs(phi0) < math.pi:
        raise ValueError(f"phi0 must satisfy 0 < |phi0| < pi (released below the top), got "
                         f"{phi0!r}")
    return c, phi0


_TURB_HINT = ("For a swing in the positive direction v² = e^(−αφ)[U₊(φᵢ) − U₊(φ)] with α = 2c: "
              "the next turning angle is the other root of U₊(φ) = U₊(φᵢ) (and U₋ for the "
              "swing back); solve it numerically, e.g. with brentq.")


def exercise_5_6_first_turning_angle(answer: Any, c: float = 0.5, phi0: float = -3.0, *,
                                     rtol: float = 1e-3) -> CheckResult:
    """The first turning angle after release from rest at ``phi0`` (radians, relative 1e-3).

    ``phi'' + c phi'|phi'| + sin phi = 0`` (``omega0 = 1``). Reference:
    ``osc.turbulent_turning_points(phi0, 2c, potential="pendulum")``.

    Examples
    --------
    >>> exercise_5_6_first_turning_angle(0.7988).correct
    True
    """
    c, phi0 = _turbulent_params(c, phi0)
    rtol = _rtol(rtol)
    ref = _turbulent_angles(c, phi0, 1)[1]
    traps = [(-phi0, "Without damping the pendulum would swing to −φ0; the damping makes the "
                     "swing shorter."),
             (math.degrees(ref), "Give the angle in radians, not degrees.")]
    return _number(answer, ref, rtol=rtol, hint=_TURB_HINT, traps=traps, fmt=_NUMBER_FORMAT)


def exercise_5_6_turning_angles(answer: Any, c: float = 0.5, phi0: float = -3.0, n: int = 4,
                                *, rtol: float = 1e-3) -> CheckResult:
    """The first ``n`` turning angles after the release (``phi0`` may lead the list).

    Tolerance ``rtol`` relative to the largest angle. Reference as in
    :func:`exercise_5_6_first_turning_angle`.

    Examples
    --------
    >>> exercise_5_6_turning_angles([0.79884, -0.51263, 0.37990, -0.30234]).correct
    True
    """
    c, phi0 = _turbulent_params(c, phi0)
    n, rtol = _int_param("n", n, 1), _rtol(rtol)
    ref = _turbulent_angles(c, phi0, n)
    return _sequence(answer, ref, rtol=rtol, hint=_TURB_HINT, fmt=_LIST_FORMAT)


# =======================================================================================
# Exercise 5.7 — Froude's pendulum
# =======================================================================================
def _froude(v0: float, delta: float, omega0: float, r0: float) -> Any:
    from .nonsmooth import froude_pendulum

    return froude_pendulum(v0=v0, delta=delta, omega0=omega0, r0=r0)


def _froude_params(v0: Any, delta: Any, omega0: Any) -> tuple[float, float, float]:
    v0, omega0 = _positive_param("v0", v0), _positive_param("omega0", omega0)
    delta = _finite_param("delta", delta)
    if delta < 0:
        raise ValueError(f"delta must be >= 0, got {delta!r}")
    return v0, delta, omega0


def exercise_5_7_fixed_point_angle(answer: Any, v0: float = 0.5, delta: float = 0.01,
                                   omega0: float = 2.0, r0: float = 1.0, *,
                                   rtol: float = 1e-4) -> CheckResult:
    """The equilibrium angle of Froude's pendulum (textbook friction law, radians).

    Reference: ``osc.froude_pendulum(v0, delta, omega0, r0=r0).fixed_point().x``.

    Examples
    --------
    >>> exercise_5_7_fixed_point_angle("asin(0.625/4)").correct
    True
    """
    v0, delta, omega0 = _froude_params(v0, delta, omega0)
    r0, rtol = _positive_param("r0", r0), _rtol(rtol)
    ref = float(_froude(v0, delta, omega0, r0).fixed_point().x)
    hint = ("At rest the shaft still slips under the pendulum at the relative speed −v0: the "
            "friction moment m_r(−v0) balances the gravity moment ω0² sin φ.")
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


def exercise_5_7_fixed_point_type(answer: Any, v0: float = 0.5, delta: float = 0.01,
                                  omega0: float = 2.0, r0: float = 1.0) -> CheckResult:
    """The type of the equilibrium of Froude's pendulum (self-excitation if unstable).

    Reference: ``osc.froude_pendulum(...).fixed_point().kind``.

    Examples
    --------
    >>> exercise_5_7_fixed_point_type("unstable focus").correct
    True
    """
    v0, delta, omega0 = _froude_params(v0, delta, omega0)
    r0 = _positive_param("r0", r0)
    ref = _froude(v0, delta, omega0, r0).fixed_point().kind
    hint = ("Linearise the friction moment about −v0: its slope acts as negative damping; "
            "compare it with 2δ and look at the characteristic equation.")
    return _kind(answer, ref, hint=hint, fmt=KIND_VOCABULARY)


@functools.lru_cache(maxsize=32)
def _detachment_threshold(v0: float, delta: float, omega0: float) -> float:
    lo, hi = 1e-6, 1.0
    while _froude(v0, delta, omega0, hi).detachment_point is not None:
        lo, hi = hi, 2 * hi
        if hi > 1e8:
            raise ValueError("no detachment threshold found below r0 = 1e8")
    if _froude(v0, delta, omega0, lo).detachment_point is None:
        raise ValueError("the pendulum never detaches for these parameters")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _froude(v0, delta, omega0, mid).detachment_point is None:
            hi = mid
        else:
            lo = mid
        if hi - lo <= 1e-13 * hi:
            break
    return 0.5 * (lo + hi)


def exercise_5_7_detachment_threshold(answer: Any, v0: float = 0.5, delta: float = 0.01,
                                      omega0: float = 2.0, *,
                                      rtol: float = 1e-4) -> CheckResult:
    """The largest static friction threshold ``r0`` for which the pendulum can detach.

    Reference: bisection on ``r0`` of whether ``osc.froude_pendulum(...)`` has a detachment
    point. Relative tolerance ``rtol`` (1e-4).

    Examples
    --------
    >>> exercise_5_7_detachment_threshold(4.01).correct
    True
    """
    v0, delta, omega0 = _froude_params(v0, delta, omega0)
    rtol = _rtol(rtol)
    ref = _detachment_threshold(v0, delta, omega0)
    hint = ("While the pendulum sticks it turns with the shaft; it can leave only where the "
            "largest friction moment the contact can give is balanced by gravity and damping, "
            "and sin φ cannot exceed its largest value.")
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


# =======================================================================================
# Exercises 5.8–5.11 — averaging
# =======================================================================================
@functools.lru_cache(maxsize=32)
def _averaged(f: str) -> Any:
    from .averaging import averaging

    return averaging(f)


def _cycles(f: str, needed: int) -> list[Any]:
    result = _averaged(_text_param("f", f))
    a_max = 12.0
    while True:
        found = result.find_cycles(a_max=a_max, samples=int(50 * a_max))
        if sum(c.stable for c in found) >= needed or a_max > 200:
            break
        a_max *= 2
    if sum(c.stable for c in found) < needed:
        raise ValueError(f"f = {f!r} has fewer than {needed} stable limit cycles with a < 400")
    return list(found)


def _stable_amplitudes(f: str, count: int) -> list[float]:
    return [c.amplitude for c in _cycles(f, count) if c.stable][:count]


_AVG_HINT = ("Average over one period with x = a cos τ, ẋ = −a sin τ: "
             "a_η = −(1/2π)∫ f(a cos τ, −a sin τ) sin τ dτ, and look for its zeros where it "
             "changes sign from positive to negative.")


def _a_eta_check(answer: Any, f: str, hint: str) -> CheckResult:
    result = _averaged(_text_param("f", f))
    names = {"a": A}
    if result.closed_form:
        reference: Any = _canon(sp.sympify(result.a_eta)).xreplace({result.symbol: A})
    else:
        reference = result.a_eta_at
    return _function(answer, reference, symbol=A, names=names, domain=(0.2, 9.0), hint=hint,
                     fmt="Give a formula in a as a string, e.g. \"a*(1 - a**2)\", or a "
                         "Python function of a.")


def exercise_5_8_a_eta(answer: Any, f: str = "sin(v)") -> CheckResult:
    """The averaged amplitude equation ``a_eta(a)`` of ``x'' + x = eps*f(x, x')``.

    ``answer``: a formula in ``a`` (``besselj(1, a)`` or ``J1(a)`` allowed), compared
    exactly with ``osc.averaging(f).a_eta``, or a callable (relative 1e-8 at sample
    amplitudes). Default ``f = sin(v)`` (textbook Exercise 5.8).

    Examples
    --------
    >>> exercise_5_8_a_eta("J1(a)").correct, exercise_5_8_a_eta("J0(a)").correct
    (True, False)
    """
    hint = ("Use the Jacobi–Anger expansion of sin(a sin τ); only one Bessel function "
            "survives the average with sin τ.")
    return _a_eta_check(answer, f, hint)


def exercise_5_8_cycle_amplitudes(answer: Any, f: str = "sin(v)", count: int = 2, *,
                                  rtol: float = 1e-4) -> CheckResult:
    """The ``count`` smallest amplitudes of *stable* limit cycles (first-order averaging).

    Reference: the zeros of ``osc.averaging(f).a_eta`` with negative slope. List, in
    increasing order; tolerance ``rtol`` relative to the largest (1e-4).

    Examples
    --------
    >>> from scipy.special import jn_zeros
    >>> z = jn_zeros(1, 3)
    >>> exercise_5_8_cycle_amplitudes([z[0], z[2]]).correct
    True
    >>> exercise_5_8_cycle_amplitudes(list(z[:2])).correct
    False
    """
    count, rtol = _int_param("count", count, 1), _rtol(rtol)
    ref = _stable_amplitudes(_text_param("f", f), count)
    hint = ("Only zeros where a_η goes from positive to negative attract nearby amplitudes; "
            "the zeros in between are unstable cycles. " + _AVG_HINT)
    return _sequence(answer, ref, rtol=rtol, hint=hint, lead_optional=False, fmt=_LIST_FORMAT)


def exercise_5_8_unstable_amplitude(answer: Any, f: str = "sin(v)", *,
                                    rtol: float = 1e-4) -> CheckResult:
    """The amplitude of the unstable cycle between the first two stable ones.

    Reference: the zero of ``osc.averaging(f).a_eta`` with positive slope between them.

    Examples
    --------
    >>> exercise_5_8_unstable_amplitude(7.0156).correct
    True
    """
    rtol = _rtol(rtol)
    cycles = _cycles(_text_param("f", f), 2)
    stable = [c.amplitude for c in cycles if c.stable][:2]
    between = [c.amplitude for c in cycles if not c.stable and stable[0] < c.amplitude < stable[1]]
    if not between:
        raise ValueError(f"f = {f!r} has no unstable cycle between its first two stable ones")
    hint = "Between two attracting amplitudes there is a repelling one: a zero of a_η " \
           "where it changes sign from negative to positive."
    return _number(answer, between[0], rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


def _amplitude_check(answer: Any, f: str, rtol: float, hint: str) -> CheckResult:
    rtol = _rtol(rtol)
    ref = _stable_amplitudes(_text_param("f", f), 1)[0]
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


def exercise_5_9_a_eta(answer: Any, f: str = "(1 - v**2/3)*v") -> CheckResult:
    """The amplitude equation of Rayleigh's equation (formula in ``a``; exact).

    Examples
    --------
    >>> exercise_5_9_a_eta("a*(4 - a**2)/8").correct
    True
    """
    hint = "Only the averages of sin²τ and sin⁴τ over a period are needed. " + _AVG_HINT
    return _a_eta_check(answer, f, hint)


def exercise_5_9_amplitude(answer: Any, f: str = "(1 - v**2/3)*v", *,
                           rtol: float = 1e-4) -> CheckResult:
    """The amplitude of the stable limit cycle of Rayleigh's equation (relative 1e-4).

    Reference: the stable zero of ``osc.averaging(f).a_eta``.

    Examples
    --------
    >>> exercise_5_9_amplitude(2).correct, exercise_5_9_amplitude(2 / 3**0.5).correct
    (True, False)
    """
    return _amplitude_check(answer, f, rtol, "Find the positive zero of the averaged "
                            "amplitude equation. " + _AVG_HINT)


def exercise_5_10_a_eta(answer: Any, f: str = "(1 - abs(x))*v") -> CheckResult:
    """The amplitude equation of ``x'' + x + mu(|x| - 1)x' = 0`` (formula in ``a``; exact).

    Examples
    --------
    >>> exercise_5_10_a_eta("-a*(4*a - 3*pi)/(6*pi)").correct
    True
    """
    hint = ("Split the period where cos τ changes sign; the average of |cos τ| sin²τ over a "
            "period has a simple closed form. " + _AVG_HINT)
    return _a_eta_check(answer, f, hint)


def exercise_5_10_amplitude(answer: Any, f: str = "(1 - abs(x))*v", *,
                            rtol: float = 1e-4) -> CheckResult:
    """The limit-cycle amplitude of ``x'' + x + mu(|x| - 1)x' = 0`` (relative 1e-4).

    Examples
    --------
    >>> exercise_5_10_amplitude("3*pi/4").correct
    True
    """
    return _amplitude_check(answer, f, rtol, "Find the positive zero of the averaged "
                            "amplitude equation. " + _AVG_HINT)


def exercise_5_10_period(answer: Any, f: str = "(1 - abs(x))*v", mu: float = 0.1, *,
                         rtol: float = 1e-4) -> CheckResult:
    """The first-order period ``2 pi / (1 + mu*omega1(a*))`` of the limit cycle.

    Reference: ``osc.averaging(f).frequency_at(a*, mu)`` at the stable amplitude ``a*``.

    Examples
    --------
    >>> import math
    >>> exercise_5_10_period(2 * math.pi).correct
    True
    """
    mu, rtol = _positive_param("mu", mu), _rtol(rtol)
    f = _text_param("f", f)
    amp = _stable_amplitudes(f, 1)[0]
    ref = 2 * math.pi / float(_averaged(f).frequency_at(amp, mu))
    hint = ("The frequency correction is the average of f(a cos τ, −a sin τ) cos τ; compute "
            "it and convert the frequency into a period.")
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


def exercise_5_11_a_eta(answer: Any, f: str = "(1 - x**4)*v") -> CheckResult:
    """The amplitude equation of ``x'' + x - eps(1 - x^4)x' = 0`` (formula in ``a``; exact).

    Examples
    --------
    >>> exercise_5_11_a_eta("a/16*(8 - a**4)").correct
    True
    """
    hint = "You need the average of cos⁴τ sin²τ over a period. " + _AVG_HINT
    return _a_eta_check(answer, f, hint)


def exercise_5_11_amplitude(answer: Any, f: str = "(1 - x**4)*v", *,
                            rtol: float = 1e-4) -> CheckResult:
    """The limit-cycle amplitude of ``x'' + x - eps(1 - x^4)x' = 0`` (relative 1e-4).

    Examples
    --------
    >>> exercise_5_11_amplitude("8**(1/4)").correct
    True
    """
    return _amplitude_check(answer, f, rtol, "Find the positive zero of the averaged "
                            "amplitude equation. " + _AVG_HINT)


# =======================================================================================
# Exercise 5.12 — relaxation oscillations
# =======================================================================================
_PHI_DEFAULT = "-(1 + x - x**2)"


@functools.lru_cache(maxsize=16)
def _relaxed(phi: str) -> Any:
    from .relaxation import relaxation

    return relaxation(phi)


_RELAX_HINT = ("Slow motion: drop the inertia term; it breaks down where the damping "
               "coefficient vanishes. Fast motion (jump): drop the restoring force; the first "
               "integral x_τ + Φ(x) = const with x_τ = 0 at both ends links fold and landing.")


def exercise_5_12_folds(answer: Any, phi: str = _PHI_DEFAULT, *,
                        rtol: float = 1e-4) -> CheckResult:
    """The two folds (ends of the slow branches) of ``x'' + x + mu*phi(x)*x' = 0``.

    Two numbers in any order; reference ``osc.relaxation(phi).folds``; relative 1e-4.
    The default ``phi`` is the textbook's ``-(1 + x - x^2)``.

    Examples
    --------
    >>> exercise_5_12_folds(["(1 - sqrt(5))/2", "(1 + sqrt(5))/2"]).correct
    True
    """
    rtol = _rtol(rtol)
    ref = _relaxed(_text_param("phi", phi)).fold_values
    return _unordered(answer, ref, rtol=rtol, hint=_RELAX_HINT,
                      fmt=_LIST_FORMAT.replace("[x1, x2, x3]", "[x1, x2]"))


def exercise_5_12_landings(answer: Any, phi: str = _PHI_DEFAULT, *,
                           rtol: float = 1e-4) -> CheckResult:
    """Where the two jumps end (two numbers, any order; ``osc.relaxation(phi).landings``).

    Examples
    --------
    >>> exercise_5_12_landings([2.736068, -1.736068]).correct
    True
    """
    rtol = _rtol(rtol)
    r = _relaxed(_text_param("phi", phi))
    hint = ("Each jump starts at a fold at rest and ends at the other root of Φ(x) = Φ(fold), "
            "where Φ' is the damping coefficient. " + _RELAX_HINT)
    return _unordered(answer, r.landing_values, rtol=rtol, hint=hint,
                      fmt=_LIST_FORMAT.replace("[x1, x2, x3]", "[x1, x2]"))


def exercise_5_12_amplitude(answer: Any, phi: str = _PHI_DEFAULT, *,
                            rtol: float = 1e-3) -> CheckResult:
    """The largest ``|x|`` on the relaxation cycle for large ``mu`` (relative 1e-3).

    Examples
    --------
    >>> exercise_5_12_amplitude(2.736).correct
    True
    """
    rtol = _rtol(rtol)
    ref = _relaxed(_text_param("phi", phi)).amplitude
    return _number(answer, ref, rtol=rtol, hint="The largest excursion is the farther of the "
                   "two landing points. " + _RELAX_HINT, fmt=_NUMBER_FORMAT)


def exercise_5_12_period_coefficient(answer: Any, phi: str = _PHI_DEFAULT, *,
                                     rtol: float = 1e-4) -> CheckResult:
    """The coefficient ``c`` of the period ``T ~ c*mu`` for large ``mu`` (relative 1e-4).

    ``answer``: a number or a numeric expression (``log`` allowed). Reference:
    ``osc.relaxation(phi).period_coefficient``.

    Examples
    --------
    >>> exercise_5_12_period_coefficient("15/4 + 2*log(2) - log(19)").correct
    True
    """
    rtol = _rtol(rtol)
    ref = float(_relaxed(_text_param("phi", phi)).period_coefficient)
    hint = ("Add the slow times of the two branches: on each, the slow first integral "
            "S(x) = ln|x| + … changes by S(fold) − S(landing).")
    return _number(answer, ref, rtol=rtol, hint=hint, fmt=_NUMBER_FORMAT)


@functools.lru_cache(maxsize=16)
def _numerical_period(phi: str, mu: float) -> float:
    from .cycles import limit_cycle
    from .lindstedt import X
    from .models import lienard_system

    damping = mu * to_expression(phi, {"x": X}, "phi")
    guess = _relaxed(phi).amplitude
    return float(limit_cycle(lienard_system(damping, X), guess=guess).period)


def exercise_5_12_numerical_period(answer: Any, mu: float = 10.0, phi: str = _PHI_DEFAULT, *,
                                   rtol: float = 1e-3) -> CheckResult:
    """The period of the limit cycle by numerical integration for the given ``mu``.

    Reference: ``osc.limit_cycle`` of the Liénard system ``x'' + mu*phi(x)*x' + x = 0``.
    Relative tolerance ``rtol`` (1e-3). The asymptotic ``c*mu`` gets its own hint.

    Examples
    --------
    >>> exercise_5_12_numerical_period(24.84).correct
    True
    """
    mu, rtol = _positive_param("mu", mu), _rtol(rtol)
    phi = _text_param("phi", phi)
    ref = _numerical_period(phi, mu)
    asym = float(_relaxed(phi).period_coefficient) * mu
    traps = [(asym, "That is the leading asymptotic value c·μ; the question asks for the period "
                    "of the integrated equation, which is longer at moderate μ.")]
    hint = ("Integrate from a point near the cycle until the transient has died out, then "
            "measure the time between successive maxima of x.")
    return _number(answer, ref, rtol=rtol, hint=hint, traps=traps, fmt=_NUMBER_FORMAT)


# =======================================================================================
# The registry of the student edition
# =======================================================================================
@dataclass(frozen=True)
class Question:
    """One question of the student edition.

    Attributes
    ----------
    exercise : str
        ``"5.1"`` … ``"5.12"``.
    key : str
        A short name, unique within the exercise (``"period"``).
    prompt : str
        The question, in MyST Markdown (it never states the answer).
    checker : str
        The name of the checker in this module.
    params : dict
        Keyword arguments passed to the checker (the exercise's parameters).
    answer_format : str
        What kind of answer is expected ("a number", "a formula in eps and a", ...).

    ``{{name}}`` in the prompt stands for the parameter ``name``; :meth:`text` fills it in,
    so that a prompt always shows the values the checker uses.

    Examples
    --------
    >>> q = QUESTIONS["5.3"][2]
    >>> q.call()
    'check.exercise_5_3_period(answer, eps=0.1, x0=1.0)'
    >>> print(q.with_params(eps=0.2).text()[:41])
    The period for $\\varepsilon = 0.2$, $x(0)
    >>> q.check(None).status
    'no answer'
    """

    exercise: str
    key: str
    prompt: str
    checker: str
    params: dict[str, Any] = field(default_factory=dict)
    answer_format: str = "a number"

    def check(self, answer: Any, **overrides: Any) -> CheckResult:
        """Run the checker on ``answer`` with the registered (or overridden) parameters."""
        return CHECKERS[self.checker](answer, **{**self.params, **overrides})

    def text(self) -> str:
        """The prompt with the parameter values filled in."""

        def value(match: re.Match) -> str:
            v = self.params[match.group(1)]
            return f"{v:g}" if isinstance(v, float) else str(v)

        return re.sub(r"\{\{(\w+)\}\}", value, self.prompt)

    def call(self, variable: str = "answer") -> str:
        """The Python call of the checker, as written into the student notebook."""
        args = "".join(f", {k}={v!r}" for k, v in self.params.items())
        return f"check.{self.checker}({variable}{args})"

    def with_params(self, **params: Any) -> Question:
        """A copy with some parameters changed (``ValueError`` for unknown names)."""
        accepted = inspect.signature(CHECKERS[self.checker]).parameters
        unknown = [k for k in params if k not in accepted or k == "answer"]
        if unknown:
            raise ValueError(f"{self.checker} has no parameter(s) {unknown}")
        return replace(self, params={**self.params, **params})


def _q(exercise: str, key: str, checker: str, prompt: str, fmt: str = "a number",
       **params: Any) -> Question:
    return Question(exercise, key, prompt, checker, params, fmt)


_NUM = "a number"
_F_EA = "a formula in `eps` and `a`, as a string"
_TYPE = "the type in words, e.g. \"unstable node\""
_LIST = "a list of numbers"

QUESTIONS: dict[str, list[Question]] = {
    "5.1": [
        _q("5.1", "angle", "exercise_5_1_equilibrium_angle",
           "For $\\omega = {{omega}}$ the bead has an equilibrium off the axis at $\\theta_0 > 0$. "
           "What is $\\theta_0$ in radians?", omega=2.0),
        _q("5.1", "bifurcation", "exercise_5_1_bifurcation_omega",
           "At which spin rate $\\omega$ do the off-axis equilibria appear?"),
        _q("5.1", "type-bottom", "exercise_5_1_equilibrium_type",
           "What type of fixed point is the bottom of the hoop, $\\theta = {{theta}}$, for "
           "$\\omega = {{omega}}$?", _TYPE, omega=2.0, theta=0.0),
        _q("5.1", "type-off-axis", "exercise_5_1_equilibrium_type",
           "And the off-axis equilibrium $\\theta_0$ for $\\omega = {{omega}}$?", _TYPE, omega=2.0,
           theta="off-axis"),
        _q("5.1", "potential", "exercise_5_1_potential",
           "Give the modified potential $\\tilde U(\\theta)$ (per unit $mgr$) for "
           "$\\omega = {{omega}}$; an additive constant does not matter.",
           "a formula in `theta` as a string (or a Python function of θ)", omega=2.0),
    ],
    "5.2": [
        _q("5.2", "omega2", "exercise_5_2_omega2",
           "The second frequency correction $\\omega_2$ of Duffing's equation "
           "(with its factor $\\varepsilon^2$).", _F_EA, g="x**3"),
        _q("5.2", "period", "exercise_5_2_period",
           "The period $T$ to second order in $\\varepsilon$.", _F_EA + " (use `pi`)",
           g="x**3"),
    ],
    "5.3": [
        _q("5.3", "energy", "exercise_5_3_energy",
           "The energy $E_0$ of the motion released from rest at $x(0) = {{x0}}$, "
           "$\\varepsilon = {{eps}}$.", eps=0.1, x0=1.0),
        _q("5.3", "turning-point", "exercise_5_3_turning_point",
           "The other turning point $x_m$ of this orbit.", eps=0.1, x0=1.0),
        _q("5.3", "period", "exercise_5_3_period",
           "The period for $\\varepsilon = {{eps}}$, $x(0) = {{x0}}$, by numerical "
           "quadrature of textbook Eq. (5.3).", eps=0.1, x0=1.0),
        _q("5.3", "x1", "exercise_5_3_x1",
           "The first correction $x_1(\\tau)$ of the variational-asymptotic method, with "
           "$x_1(0) = x_1'(0) = 0$.", "a formula in `eps`, `a` and `tau`, as a string",
           g="x**2"),
        _q("5.3", "omega2", "exercise_5_3_omega2",
           "The second frequency correction $\\omega_2$ (with its factor "
           "$\\varepsilon^2$).", _F_EA, g="x**2"),
        _q("5.3", "series-period", "exercise_5_3_series_period",
           "The period from the second-order series, for $\\varepsilon = {{eps}}$, "
           "$a = {{x0}}$.",
           eps=0.1, x0=1.0),
    ],
    "5.4": [
        _q("5.4", "type-underdamped", "exercise_5_4_fixed_point_type",
           "Type of the fixed point $(0, 0)$ for $\\delta = {{delta}}$.", _TYPE, delta=0.5, n=0),
        _q("5.4", "type-overdamped", "exercise_5_4_fixed_point_type",
           "Type of the fixed point $(0, 0)$ for $\\delta = {{delta}}$.", _TYPE, delta=2.0, n=0),
        _q("5.4", "type-top", "exercise_5_4_fixed_point_type",
           "Type of the fixed point $(\\pi, 0)$ for $\\delta = {{delta}}$.", _TYPE, delta=0.5, n=1),
        _q("5.4", "eigenvalues", "exercise_5_4_saddle_eigenvalues",
           "The two eigenvalues of the linearisation at $(\\pi, 0)$ for $\\delta = {{delta}}$.",
           "a list of two numbers (or two formula strings in `delta`)", delta=0.5),
        _q("5.4", "critical", "exercise_5_4_critical_delta",
           "The damping ratio $\\delta$ at which $(0, 0)$ changes from a focus to a node."),
    ],
    "5.5": [
        _q("5.5", "turning-points", "exercise_5_5_turning_points",
           "The positions (cm) where the mass is momentarily at rest, from the release "
           "$x_0 = {{x0}}$ cm up to and including the position where it stays.", _LIST,
           k=2.0, f=1.0, half_width=1.0, x0=-3.0),
        _q("5.5", "energies", "exercise_5_5_energies",
           "The energies (N·cm) at these positions.", _LIST,
           k=2.0, f=1.0, half_width=1.0, x0=-3.0),
        _q("5.5", "half-vibrations", "exercise_5_5_half_vibrations",
           "The number of half vibrations.", "a whole number",
           k=2.0, f=1.0, half_width=1.0, x0=-3.0),
        _q("5.5", "sticky-zone", "exercise_5_5_sticky_half_width",
           "Half the width (cm) of the sticky zone, where a mass at rest stays at rest.",
           k=2.0, f=1.0, half_width=1.0),
    ],
    "5.6": [
        _q("5.6", "first", "exercise_5_6_first_turning_angle",
           "With $c = {{c}}$ ($\\omega_0 = 1$) the pendulum is released from rest at "
           "$\\varphi_0 = {{phi0}}$ rad. At which angle does it first come to rest?",
           c=0.5, phi0=-3.0),
        _q("5.6", "sequence", "exercise_5_6_turning_angles",
           "The first {{n}} turning angles after the release.", _LIST, c=0.5, phi0=-3.0, n=4),
    ],
    "5.7": [
        _q("5.7", "angle", "exercise_5_7_fixed_point_angle",
           "With the textbook's friction law (Fig. 5.14, $r_0 = {{r0}}$), $v_0 = {{v0}}$, "
           "$\\delta = {{delta}}$ and $\\omega_0 = {{omega0}}$: the equilibrium angle "
           "$\\varphi_0$.",
           v0=0.5, delta=0.01, omega0=2.0, r0=1.0),
        _q("5.7", "type", "exercise_5_7_fixed_point_type",
           "The type of this equilibrium (does the pendulum excite itself?).", _TYPE,
           v0=0.5, delta=0.01, omega0=2.0, r0=1.0),
        _q("5.7", "threshold", "exercise_5_7_detachment_threshold",
           "The largest threshold $r_0$ for which the pendulum can still detach from the "
           "shaft.", v0=0.5, delta=0.01, omega0=2.0),
    ],
    "5.8": [
        _q("5.8", "a-eta", "exercise_5_8_a_eta",
           "The averaged amplitude equation $a_{,\\eta} = F(a)$: give $F(a)$.",
           "a formula in `a` as a string (`besselj(n, a)` or `J1(a)` allowed)", f="sin(v)"),
        _q("5.8", "stable", "exercise_5_8_cycle_amplitudes",
           "The amplitudes of the {{count}} smallest stable limit cycles, in increasing "
           "order.", _LIST, f="sin(v)",
           count=2),
        _q("5.8", "unstable", "exercise_5_8_unstable_amplitude",
           "The amplitude of the unstable limit cycle between them.", f="sin(v)"),
    ],
    "5.9": [
        _q("5.9", "a-eta", "exercise_5_9_a_eta",
           "The averaged amplitude equation of Rayleigh's equation: give $a_{,\\eta}$ as a "
           "function of $a$.", "a formula in `a` as a string", f="(1 - v**2/3)*v"),
        _q("5.9", "amplitude", "exercise_5_9_amplitude",
           "The amplitude of its limit cycle for small $\\varepsilon$.", f="(1 - v**2/3)*v"),
    ],
    "5.10": [
        _q("5.10", "a-eta", "exercise_5_10_a_eta",
           "The averaged amplitude equation: give $a_{,\\eta}$ as a function of $a$.",
           "a formula in `a` as a string (use `pi`)", f="(1 - abs(x))*v"),
        _q("5.10", "amplitude", "exercise_5_10_amplitude",
           "The amplitude of the limit cycle for small $\\mu$.", f="(1 - abs(x))*v"),
        _q("5.10", "period", "exercise_5_10_period",
           "Its period (in units of the dimensionless time) for $\\mu = {{mu}}$, to first order.",
           f="(1 - abs(x))*v", mu=0.1),
    ],
    "5.11": [
        _q("5.11", "a-eta", "exercise_5_11_a_eta",
           "The averaged amplitude equation: give $a_{,\\eta}$ as a function of $a$.",
           "a formula in `a` as a string", f="(1 - x**4)*v"),
        _q("5.11", "amplitude", "exercise_5_11_amplitude",
           "The amplitude of the limit cycle for small $\\varepsilon$.", f="(1 - x**4)*v"),
    ],
    "5.12": [
        _q("5.12", "folds", "exercise_5_12_folds",
           "The two values of $x$ where the slow motion breaks down.",
           "a list of two numbers (or numeric expressions as strings)", phi=_PHI_DEFAULT),
        _q("5.12", "landings", "exercise_5_12_landings",
           "The two values of $x$ where the jumps end.",
           "a list of two numbers (or numeric expressions as strings)", phi=_PHI_DEFAULT),
        _q("5.12", "coefficient", "exercise_5_12_period_coefficient",
           "The coefficient $c$ of the asymptotic period $T \\approx c\\,\\mu$.",
           "a number (or a numeric expression such as a sum of logarithms)", phi=_PHI_DEFAULT),
        _q("5.12", "numerical-period", "exercise_5_12_numerical_period",
           "The period of the limit cycle by numerical integration for $\\mu = {{mu}}$.",
           mu=10.0, phi=_PHI_DEFAULT),
    ],
}

CHECKERS: dict[str, Callable[..., CheckResult]] = {
    name: globals()[name] for name in __all__ if name.startswith("exercise_")
}
