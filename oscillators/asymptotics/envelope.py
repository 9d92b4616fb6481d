"""The amplitude law of the averaging method against a simulated oscillation.

:func:`envelope_comparison` integrates ``x'' + x = eps*f(x, x')`` from ``(a0, 0)`` and
compares the maxima of ``x(t)`` with the envelope ``a(eps*t)`` that the averaged equation
``da/deta = A(a)`` predicts (textbook Sec. 5.4): the deviation is ``O(eps)``. The module
holds that function and its result, :class:`EnvelopeComparison`. ``f`` is read once, by
:func:`~oscillators.asymptotics.averaging.averaging`; the simulated system is built from
what it read.

Examples
--------
>>> cmp = envelope_comparison("(1 - x**2)*v", 0.1, 4.0, 60.0)
>>> bool(cmp.max_deviation < 0.05)
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from oscillators.asymptotics.averaging import AveragingResult, averaging
from oscillators.core import validate as val
from oscillators.core.simulate import simulate
from oscillators.core.system import System
from oscillators.models.self_excited import weakly_nonlinear

__all__ = ["EnvelopeComparison", "envelope_comparison"]

Array = np.ndarray


@dataclass(frozen=True)
class EnvelopeComparison:
    """A simulation of ``x'' + x = eps*f(x, x')`` beside its averaged amplitude.

    Attributes
    ----------
    eps, a0 : float
        The small parameter and the start ``(a0, 0)``.
    t, x : ndarray
        The simulated motion.
    envelope : ndarray
        The amplitude ``a(eps*t)`` of the averaging method at the times ``t``.
    peak_times, peaks : ndarray
        Times and values of the maxima of ``x(t)`` (the start included).
    peak_envelope : ndarray
        ``a(eps*t)`` at the peak times.
    max_deviation : float
        ``max |peaks - peak_envelope|``; first-order averaging makes it ``O(eps)``.
    averaged : AveragingResult
        The amplitude and frequency equations that were used.

    Examples
    --------
    >>> c = envelope_comparison("-v", 0.2, 1.5, 20.0)     # linear damping: a = a0 exp(-eta/2)
    >>> c.averaged.a_eta, c.peaks.size == c.peak_envelope.size, bool(c.max_deviation < 1e-6)
    (-a/2, True, True)
    """

    eps: float
    a0: float
    t: Array
    x: Array
    envelope: Array
    peak_times: Array
    peaks: Array
    peak_envelope: Array
    max_deviation: float
    averaged: AveragingResult


def envelope_comparison(
    f: Any = "(1 - x**2)*v", eps: float = 0.1, a0: float = 4.0, t_end: float | None = None,
    *, n_points: int | None = None,
) -> EnvelopeComparison:
    """Simulate ``x'' + x = eps*f(x, x')`` from ``(a0, 0)`` and average it (Eq. (5.31)).

    Parameters
    ----------
    f : str, sympy expression or callable
        The perturbation, as for :func:`~oscillators.asymptotics.averaging.averaging`
        (default: van der Pol's ``(1 - x**2)*v``).
    eps : float
        ``eps > 0``.
    a0 : float
        Initial amplitude, > 0.
    t_end : float, optional
        End of the simulation; default ``6/eps`` clipped to ``[30, 600]``.
    n_points : int, optional
        Output samples; default 40 per unit time (at least 2001).

    Examples
    --------
    >>> c = envelope_comparison("(1 - x**2)*v", 0.1, 4.0, 30.0)
    >>> c.averaged.f                                  # f as read, once, by averaging
    v*(1 - x**2)
    >>> round(float(c.envelope[-1]), 4), bool(c.max_deviation < 0.1)
    (2.0384, True)
    """
    eps = val.positive("eps", eps)
    a0 = val.magnitude("a0", val.positive("a0", a0))
    if t_end is None:
        t_end = min(max(6.0 / eps, 30.0), 600.0)
    t_end = val.positive("t_end", t_end)
    if n_points is None:
        n_points = max(2001, int(40 * t_end))
    n_points = val.integer("n_points", n_points, low=2)
    averaged = averaging(f)  # the one reading of f (text through the formula grammar)
    system = weakly_nonlinear(_perturbation(f, averaged), eps)
    tr = simulate(system, (a0, 0.0), t_end, events="maximum", n_points=n_points,
                  method=_method(system, a0))
    if not tr.success:
        raise ValueError(f"the simulation failed: {tr.message}")
    peak_times = np.concatenate([[0.0], tr.events["maximum"]])
    peaks = np.concatenate([[a0], tr.event_states["maximum"][:, 0]])
    envelope = np.asarray(averaged.envelope(a0, eps * tr.t), dtype=float)
    peak_envelope = np.asarray(averaged.envelope(a0, eps * peak_times), dtype=float)
    return EnvelopeComparison(
        eps=eps, a0=a0, t=tr.t, x=tr.x, envelope=envelope, peak_times=peak_times,
        peaks=peaks, peak_envelope=peak_envelope,
        max_deviation=float(np.max(np.abs(peaks - peak_envelope))), averaged=averaged,
    )


#: The damping rate |da/dv| at the release above which the simulation is stiff: released
#: far out (van der Pol eps = 0.1 at a0 = 1e3: rate 1e5) an explicit solver would take
#: minutes, LSODA (which switches to a stiff method) a fraction of a second. The book's
#: releases (rate below 25) keep the default solver, so their numbers are unchanged.
STIFF_RATE = 100.0


def _method(system: System, a0: float) -> str | None:
    h = 1e-6 * max(1.0, abs(a0))
    with np.errstate(all="ignore"):
        rate = abs(float(system.accel(a0, h)) - float(system.accel(a0, -h))) / (2 * h)
    return "LSODA" if not rate <= STIFF_RATE else None


def _perturbation(f: Any, averaged: AveragingResult) -> Any:
    """What ``averaging`` read from ``f``: its expression, else the callable ``f(x, v)``."""
    if averaged.f is not None:
        return averaged.f
    return f.f if isinstance(f, System) else f
