"""Checkers of Exercises 5.8–5.11: averaged amplitude equations and their limit cycles."""

from __future__ import annotations

import functools
import math
from typing import Any

import sympy as sp

from oscillators.teaching.check._answers import LIST_FORMAT, NUMBER_FORMAT, A, canonical
from oscillators.teaching.check._judge import judge_number, judge_sequence
from oscillators.teaching.check._judge_formula import judge_function
from oscillators.teaching.check._params import int_param, positive_param, rtol_param, text_param
from oscillators.teaching.check._result import CheckResult

__all__ = []

@functools.lru_cache(maxsize=32)
def _averaged(f: str) -> Any:
    from oscillators.asymptotics.averaging import averaging

    return averaging(f)


def _cycles(f: str, needed: int) -> list[Any]:
    result = _averaged(text_param("f", f))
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


#: How a_η is found: the hint of the questions that ask for it (an a_η question is about
#: the formula, not its zeros).
_AVG_HINT = ("Average over one period with x = a cos τ, ẋ = −a sin τ: "
             "a_η = −(1/2π)∫ f(a cos τ, −a sin τ) sin τ dτ.")

#: Where the limit cycles are: the hint of the questions that ask for amplitudes.
_ZEROS_HINT = ("A limit cycle's amplitude is a zero of a_η; it is stable where a_η changes "
               "sign from positive to negative. " + _AVG_HINT)


def _a_eta_check(answer: Any, f: str, hint: str, default: str) -> CheckResult:
    """Judge an a_η formula; the exercise's own ``hint`` only for its ``default`` f."""
    f = text_param("f", f)
    hint = hint + " " + _AVG_HINT if f == default else _AVG_HINT
    result = _averaged(f)
    names = {"a": A}
    if result.closed_form:
        reference: Any = canonical(sp.sympify(result.a_eta)).xreplace({result.symbol: A})
    else:
        reference = result.a_eta_at
    return judge_function(answer, reference, symbol=A, names=names, domain=(0.2, 9.0), hint=hint,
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
    return _a_eta_check(answer, f, hint, "sin(v)")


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
    count, rtol = int_param("count", count, 1), rtol_param(rtol)
    ref = _stable_amplitudes(text_param("f", f), count)
    hint = ("Only zeros where a_η goes from positive to negative attract nearby amplitudes; "
            "the zeros in between are unstable cycles. " + _AVG_HINT)
    return judge_sequence(answer, ref, rtol=rtol, hint=hint, lead_optional=False, fmt=LIST_FORMAT)


def exercise_5_8_unstable_amplitude(answer: Any, f: str = "sin(v)", *,
                                    rtol: float = 1e-4) -> CheckResult:
    """The amplitude of the unstable cycle between the first two stable ones.

    Reference: the zero of ``osc.averaging(f).a_eta`` with positive slope between them.

    Examples
    --------
    >>> exercise_5_8_unstable_amplitude(7.0156).correct
    True
    """
    rtol = rtol_param(rtol)
    cycles = _cycles(text_param("f", f), 2)
    stable = [c.amplitude for c in cycles if c.stable][:2]
    between = [c.amplitude for c in cycles if not c.stable and stable[0] < c.amplitude < stable[1]]
    if not between:
        raise ValueError(f"f = {f!r} has no unstable cycle between its first two stable ones")
    hint = "Between two attracting amplitudes there is a repelling one: a zero of a_η " \
           "where it changes sign from negative to positive."
    return judge_number(answer, between[0], rtol=rtol, hint=hint, fmt=NUMBER_FORMAT)


def _amplitude_check(answer: Any, f: str, rtol: float, hint: str) -> CheckResult:
    rtol = rtol_param(rtol)
    ref = _stable_amplitudes(text_param("f", f), 1)[0]
    return judge_number(answer, ref, rtol=rtol, hint=hint, fmt=NUMBER_FORMAT)


def exercise_5_9_a_eta(answer: Any, f: str = "(1 - v**2/3)*v") -> CheckResult:
    """The amplitude equation of Rayleigh's equation (formula in ``a``; exact).

    Examples
    --------
    >>> exercise_5_9_a_eta("a*(4 - a**2)/8").correct
    True
    """
    hint = ("With ẋ = −a sin τ, f(x, ẋ) sin τ has a term in sin²τ and one in sin⁴τ: only "
            "their averages over a period are needed.")
    return _a_eta_check(answer, f, hint, "(1 - v**2/3)*v")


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
                            "amplitude equation. " + _ZEROS_HINT)


def exercise_5_10_a_eta(answer: Any, f: str = "(1 - abs(x))*v") -> CheckResult:
    """The amplitude equation of ``x'' + x + mu(|x| - 1)x' = 0`` (formula in ``a``; exact).

    Examples
    --------
    >>> exercise_5_10_a_eta("-a*(4*a - 3*pi)/(6*pi)").correct
    True
    """
    hint = ("Split the period where cos τ changes sign; the average of |cos τ| sin²τ over a "
            "period has a simple closed form.")
    return _a_eta_check(answer, f, hint, "(1 - abs(x))*v")


def exercise_5_10_amplitude(answer: Any, f: str = "(1 - abs(x))*v", *,
                            rtol: float = 1e-4) -> CheckResult:
    """The limit-cycle amplitude of ``x'' + x + mu(|x| - 1)x' = 0`` (relative 1e-4).

    Examples
    --------
    >>> exercise_5_10_amplitude("3*pi/4").correct
    True
    """
    return _amplitude_check(answer, f, rtol, "Find the positive zero of the averaged "
                            "amplitude equation. " + _ZEROS_HINT)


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
    mu, rtol = positive_param("mu", mu), rtol_param(rtol)
    f = text_param("f", f)
    amp = _stable_amplitudes(f, 1)[0]
    frequency = float(_averaged(f).frequency_at(amp, mu))
    if not 0.5 <= frequency <= 1.5:  # the first-order correction must stay a correction
        raise ValueError(
            f"mu = {mu:g} is too large for the first-order frequency of f = {f}: "
            f"1 + mu*omega1(a*) = {frequency:.4g} at a* = {amp:.4g}; the expansion needs "
            "|mu*omega1(a*)| <= 1/2")
    ref = 2 * math.pi / frequency
    hint = ("The frequency correction is the average of f(a cos τ, −a sin τ) cos τ; compute "
            "it and convert the frequency into a period.")
    return judge_number(answer, ref, rtol=rtol, hint=hint, fmt=NUMBER_FORMAT)


def exercise_5_11_a_eta(answer: Any, f: str = "(1 - x**4)*v") -> CheckResult:
    """The amplitude equation of ``x'' + x - eps(1 - x^4)x' = 0`` (formula in ``a``; exact).

    Examples
    --------
    >>> exercise_5_11_a_eta("a/16*(8 - a**4)").correct
    True
    """
    hint = "You need the average of cos⁴τ sin²τ over a period."
    return _a_eta_check(answer, f, hint, "(1 - x**4)*v")


def exercise_5_11_amplitude(answer: Any, f: str = "(1 - x**4)*v", *,
                            rtol: float = 1e-4) -> CheckResult:
    """The limit-cycle amplitude of ``x'' + x - eps(1 - x^4)x' = 0`` (relative 1e-4).

    Examples
    --------
    >>> exercise_5_11_amplitude("8**(1/4)").correct
    True
    """
    return _amplitude_check(answer, f, rtol, "Find the positive zero of the averaged "
                            "amplitude equation. " + _ZEROS_HINT)
