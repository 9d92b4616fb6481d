"""Where and when an oscillator on a moving belt or shaft sticks to it.

* :func:`stick_intervals` lists the time intervals a hybrid (stick-slip) trajectory spends
  stuck to the belt (textbook Fig. 5.21);
* :func:`sticky_set` gives *all* the points of the jump line ``v = v0`` where a belt or
  shaft can carry the oscillator along (for Froude's pendulum: two arcs per turn).

Examples
--------
>>> import oscillators as osc
>>> tr = osc.stick_slip().integrate((1.0, 0.0), 30.0)
>>> len(stick_intervals(tr)) >= 1
True
"""

from __future__ import annotations

import math

import numpy as np

from oscillators.core.system import Trajectory
from oscillators.models.friction.belt import BeltFriction

__all__ = ["stick_intervals", "sticky_set"]


def stick_intervals(trajectory: Trajectory) -> list[tuple[float, float]]:
    """The time intervals ``(t_start, t_end)`` a hybrid trajectory spends sticking.

    Uses the mode of each sample (``trajectory.modes``); the samples of an event-driven
    run include both ends of every mode, so the interval ends are exact.

    Examples
    --------
    >>> import oscillators as osc
    >>> c = osc.stick_slip_cycle(osc.stick_slip())
    >>> [(round(a, 4), round(b, 4)) for a, b in stick_intervals(c.orbit)]
    [(4.8714, 7.2587)]
    """
    modes = getattr(trajectory, "modes", None)
    if not isinstance(trajectory, Trajectory) or modes is None:
        raise ValueError("trajectory must be a Trajectory of a friction oscillator (with modes)")
    t = np.asarray(trajectory.t, float)
    stuck = np.asarray([m == "stick" for m in modes])
    out = []
    k = 0
    while k < len(t):
        if not stuck[k]:
            k += 1
            continue
        j = k
        while j + 1 < len(t) and stuck[j + 1]:
            j += 1
        end = t[j + 1] if j + 1 < len(t) else t[j]
        if end > t[k]:
            out.append((float(t[k]), float(end)))
        k = j + 1
    return out


def sticky_set(system: BeltFriction) -> list[tuple[float, float]]:
    """Every stretch of the jump line ``v = v0`` on which the belt or shaft can carry along.

    Sticking needs the friction that holds the oscillator at the belt speed, ``g(x) +
    2 delta v0``, to stay within ``[-r0, r0]``. For the linear spring this is one segment
    (textbook: ``-r0 - 2 delta v0 < x < r0 - 2 delta v0``). For Froude's pendulum,
    ``g = omega0**2 sin(phi)``, the condition repeats with period ``2 pi`` and holds on
    *two* arcs per turn, one around ``phi = 0`` and one around ``phi = pi`` (they merge
    into one arc, or the whole circle, when ``r0`` is large).

    Returns
    -------
    list of (float, float)
        For the linear spring ``[(x_A, x_C)]``. For the pendulum arcs ``(start, end)``
        with ``start`` in ``[-pi, pi)`` and ``end > start`` (understood mod ``2 pi``);
        ``[(-pi, pi)]`` when the pendulum sticks everywhere.

    Examples
    --------
    >>> import oscillators as osc
    >>> [tuple(round(e, 4) for e in arc) for arc in sticky_set(osc.froude_pendulum())]
    [(-0.2553, 0.2501), (2.8915, 3.3969)]
    """
    if not isinstance(system, BeltFriction):
        raise ValueError("system must come from stick_slip() or froude_pendulum(), got "
                         f"{type(system).__name__}")
    lo_val = -system.r0 - 2 * system.delta * system.v0
    hi_val = system.r0 - 2 * system.delta * system.v0
    if system.restoring == "linear":
        return [(lo_val, hi_val)]
    w2 = system.omega0**2
    lo, hi = lo_val / w2, hi_val / w2
    # lo = -hi - 4 delta v0 / omega0^2 <= -hi: hi >= 1 implies lo <= -1
    if hi >= 1:
        return [(-math.pi, math.pi)]
    if lo <= -1:  # one arc through 3 pi/2 (= -pi/2), where sin(phi) <= hi
        arcs = [(math.pi - math.asin(hi), 2 * math.pi + math.asin(hi))]
    else:
        arcs = [(math.asin(lo), math.asin(hi)),
                (math.pi - math.asin(hi), math.pi - math.asin(lo))]
    return sorted(_normalised(a, b) for a, b in arcs)


def _normalised(start: float, end: float) -> tuple[float, float]:
    """The arc shifted by a multiple of ``2 pi`` so that ``start`` lies in ``[-pi, pi)``."""
    k = math.floor((start + math.pi) / (2 * math.pi))
    return start - 2 * math.pi * k, end - 2 * math.pi * k
