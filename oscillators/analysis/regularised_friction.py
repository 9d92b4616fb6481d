"""A belt or shaft oscillator with its set-valued friction smoothed, to cross-check sticking.

The hybrid integration of :class:`~oscillators.models.friction.BeltFriction` treats
sticking as a mode of its own, whose motion and end are known in closed form.
:func:`regularised_run` integrates the same oscillator as one smooth ODE instead, the way
one would without the hybrid machinery: the jump of the friction law at zero relative
velocity is replaced by a ``tanh`` blend of its two branches over the width ``w``,

``r_w(v) = (1 - tanh(v/w))/2 * r_minus(v) + (1 + tanh(v/w))/2 * r_plus(v)``,

and ``scipy.integrate.solve_ivp`` (LSODA, small steps) follows it. Near the belt speed the
blended friction is a steep falling slope of about ``-r0/w``: the relative velocity relaxes
within a time of order ``w/r0`` to a value of order ``w`` and stays there as long as the
friction needed to ride along stays below the threshold. So the regularised model sticks
approximately; its states, its returns to the jump line and its period tend to the hybrid
ones as ``w -> 0``, with errors of order ``w``.

One quantity converges slowly: the *exit* from the band ``|v - v0| < BAND * w``. At the
detachment point the slip leaves the jump line tangentially (``v - v0`` falls like the
square of the time since), so any band is left ``O(sqrt(BAND * w))`` after the grip breaks.
Measure the end of a stick by the position instead (the textbook's detachment condition
on the regularised ``x(t)``), not by the band exit. The module holds
:func:`regularised_run` and its result, :class:`RegularisedRun`.

Examples
--------
>>> import oscillators as osc
>>> run = regularised_run(osc.stick_slip(), (0.0, 0.5), 3.0)     # on the belt at x = 0
>>> (t_in, t_out), = run.stick_intervals
>>> t_in, round(float(run.sol(1.98)[0]), 4)                       # carried along at v0
(0.0, 0.99)
>>> bool(1.98 < t_out < 2.0)                     # lets go at x_C = 0.99, t = 1.98, seen late
True
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from oscillators.core import validate as val
from oscillators.models.friction.belt import BeltFriction

__all__ = ["BAND", "RegularisedRun", "regularised_run"]

Array = np.ndarray

#: The regularised motion counts as stuck while ``|v - v0| < BAND * width``: there the
#: blend differs from the branches by more than ``tanh`` rounding (``1 - tanh(10) = 4e-9``).
BAND = 10.0


@dataclass(frozen=True)
class RegularisedRun:
    """A motion of a belt or shaft oscillator with smoothed friction (:func:`regularised_run`).

    Attributes
    ----------
    t, x, v : ndarray
        Samples of the motion.
    sol : callable
        Dense output: ``sol(t)`` is the state ``(x, v)`` at any time in the run.
    width : float
        The regularisation width ``w`` of the friction law.
    stick_intervals : list of (float, float)
        The completed intervals in which ``|v - v0| < BAND * width`` (approximate sticking),
        as (entry time, exit time).
    stuck_since : float or None
        The entry time of a stick that lasts until the end of the run, else None.
    success : bool
        Whether ``solve_ivp`` reached the end of the run.

    Examples
    --------
    >>> import oscillators as osc
    >>> run = regularised_run(osc.froude_pendulum(omega0=0.9), (0.0, 0.5), 20.0)
    >>> run.stick_intervals, run.stuck_since                # never lets go: r0 > 0.81 + 0.01
    ([], 0.0)
    >>> bool(abs(run.x[-1] - 0.5 * 20.0) < 1e-3)             # turning with the shaft
    True
    """

    t: Array
    x: Array
    v: Array
    sol: Callable[[float | Array], Array]
    width: float
    stick_intervals: list[tuple[float, float]]
    stuck_since: float | None
    success: bool


def _friction(system: BeltFriction, width: float) -> Callable[[float], float]:
    rm, rp = system.r_minus, system.r_plus

    def r(vr: float) -> float:
        s = math.tanh(vr / width)
        return 0.5 * (1 - s) * rm(vr) + 0.5 * (1 + s) * rp(vr)

    return r


def regularised_run(
    system: BeltFriction,
    y0: Sequence[float],
    t_end: float,
    *,
    width: float = 1e-5,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    n_points: int = 2001,
) -> RegularisedRun:
    """Integrate a belt or shaft oscillator with its friction jump smoothed over ``width``.

    ``x'' + 2 delta x' + g(x) = r_w(x' - v0)``, with ``r_w`` the ``tanh`` blend of the two
    branches of the system's friction law (see the module text), from ``y0`` to ``t_end``
    with LSODA. The times at which ``|v - v0|`` enters and leaves ``BAND * width`` are
    located as events.

    Parameters
    ----------
    system : BeltFriction
        From :func:`~oscillators.models.friction.stick_slip` or
        :func:`~oscillators.models.friction.froude_pendulum`. Its static threshold ``r0``
        must equal ``r(0-)`` and ``-r(0+)`` (as in the textbook's law): the blend cannot
        hold more than the branches give at zero relative velocity.
    y0 : (float, float)
        Initial state ``(x, v)``.
    t_end : float
        End of the run, > 0.
    width : float
        Regularisation width, in ``(0, 0.01]``; the states, the returns to the jump line
        and the period are off the hybrid ones by ``O(width)``.
    rtol, atol : float
        Tolerances of ``solve_ivp``.
    n_points : int
        Number of samples in ``t, x, v`` (>= 2).

    Returns
    -------
    RegularisedRun

    Raises
    ------
    ValueError
        For a system that is not a belt oscillator, a threshold ``r0`` above what the
        branches give at zero relative velocity, or a bad ``y0``, ``t_end``, ``width``,
        ``rtol``, ``atol`` or ``n_points``.

    Examples
    --------
    >>> import oscillators as osc
    >>> run = regularised_run(osc.stick_slip(), (0.7, 0.0), 60.0)       # width 1e-5
    >>> cycle = osc.stick_slip_cycle(osc.stick_slip())
    >>> (a, _), (b, _) = run.stick_intervals[-2:]      # two returns to the jump line at B
    >>> round(b - a, 3), round(cycle.period, 3)        # the period, to O(width)
    (7.259, 7.259)
    """
    if not isinstance(system, BeltFriction):
        raise ValueError("system must come from stick_slip() or froude_pendulum(), got "
                         f"{type(system).__name__}")
    r0 = system.r0
    at_zero = (system.r_minus(0.0), -system.r_plus(0.0))
    if any(abs(r - r0) > 1e-12 * r0 for r in at_zero):
        raise ValueError(f"r0 = {r0:g} must equal r(0-) = {at_zero[0]:g} and -r(0+) = "
                         f"{at_zero[1]:g} for the regularised friction law")
    y = val.state("y0", y0)
    if y.shape != (2,):
        raise ValueError("y0 must be one state (x, v)")
    t_end = val.positive("t_end", t_end)
    width = val.in_range("width", width, 0.0, 0.01, low_open=True)
    rtol = val.in_range("rtol", rtol, 1e-13, 1e-3)
    atol = val.positive("atol", atol)
    n_points = val.integer("n_points", n_points, 2)

    v0, d2, g = system.v0, 2 * system.delta, system.g
    r = _friction(system, width)
    band = BAND * width

    def rhs(t: float, s: Array) -> list[float]:
        return [s[1], r(s[1] - v0) - d2 * s[1] - g(s[0])]

    def edge(offset: float, direction: float) -> Callable[[float, Array], float]:
        def event(t: float, s: Array) -> float:
            return s[1] - v0 - offset
        event.direction = direction  # type: ignore[attr-defined]
        return event

    # entries into the band: up through -band, down through +band; exits: the reverse
    events = [edge(-band, 1.0), edge(band, -1.0), edge(-band, -1.0), edge(band, 1.0)]
    sol = solve_ivp(rhs, (0.0, t_end), y, method="LSODA", events=events, dense_output=True,
                    rtol=rtol, atol=atol)
    crossings = sorted([(float(tc), True) for k in (0, 1) for tc in sol.t_events[k]]
                       + [(float(tc), False) for k in (2, 3) for tc in sol.t_events[k]])
    inside_since = 0.0 if abs(y[1] - v0) < band else None
    intervals: list[tuple[float, float]] = []
    for tc, entering in crossings:
        if entering and inside_since is None:
            inside_since = tc
        elif not entering and inside_since is not None:
            intervals.append((inside_since, tc))
            inside_since = None
    t = np.linspace(0.0, float(sol.t[-1]), n_points)
    x, v = sol.sol(t)
    return RegularisedRun(t=t, x=x, v=v, sol=sol.sol, width=width, stick_intervals=intervals,
                          stuck_since=inside_since,
                          success=bool(sol.success))
