"""Walking out of a potential well: the first wall at an energy, the first barrier top.

From a point inside a well, ``U`` is sampled outwards in one direction, in chunks of
doubling length, and every sampled local maximum is refined (so that a barrier narrower
than the sampling still counts). :func:`first_wall` finds where ``U`` first reaches an
energy (a turning point), :func:`first_top` the first local maximum (a saddle of the
phase plane); :mod:`oscillators.analysis.energy` builds its turning points and separatrix
energies on them.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from oscillators.core.system import System

__all__ = []

#: A function of one float, such as the potential ``U(x)``.
Fn = Callable[[float], float]

_CHUNK = 256  # samples per chunk when walking outwards from the bottom of a well

_REACH = 1e6  # how far (in units of the coordinate) a well is searched for a wall

#: A barrier top within this many units of rounding (relative to ``max(1, |energy|)``) of
#: the energy counts as the top itself (the energy of a separatrix).
_TOP_ULPS = 8


def search_reach(system: System) -> float:
    """How far from the bottom a well is searched: one turn for an angle, else far."""
    return 2 * math.pi if system.angle else _REACH


def _samples(u: Fn, start: float, sign: int, reach: float) -> Iterator[tuple[float, float]]:
    """``(d, U(start + sign d))`` for d = 0, then chunks of doubling length up to ``reach``."""
    yield 0.0, u(start)
    lo, length = 0.0, 1.0
    while lo < reach:
        for d in np.linspace(lo, min(lo + length, reach), _CHUNK + 1)[1:]:
            with np.errstate(all="ignore"):
                ud = u(start + sign * d)
            if np.isnan(ud):
                raise ValueError(f"the potential is not finite at x = {start + sign * d}")
            yield float(d), ud
        lo, length = min(lo + length, reach), 2 * length


def _local_top(u: Fn, start: float, sign: int, window: list) -> tuple[float, float] | None:
    """Refine a sampled local maximum of U: ``(d, U)`` at the top, or None."""
    (d0, u0), (_, u1), (d2, u2) = window
    if not (u1 > u0 and u1 >= u2):
        return None
    top = minimize_scalar(
        lambda t: -u(start + sign * t), bounds=(d0, d2), method="bounded", options={"xatol": 1e-13}
    )
    return float(top.x), float(-top.fun)


def first_wall(u: Fn, energy: float, start: float, sign: int, reach: float) -> tuple[float, bool]:
    """Distance from ``start`` (in direction ``sign``) to the first point with ``U = energy``.

    Returns ``(d, at_top)``; ``at_top`` is True when that point is (numerically) a maximum of
    ``U`` (the energy of a separatrix); ``d`` is inf if there is no wall within ``reach``.
    A sampled local maximum is refined, so that a barrier narrower than the sampling still
    counts as a wall.
    """

    def gap(t: float) -> float:
        return u(start + sign * t) - energy

    tol = _TOP_ULPS * np.finfo(float).eps * max(1.0, abs(energy))
    window: list[tuple[float, float]] = []
    for d, ud in _samples(u, start, sign, reach):
        if window and not ud < energy:
            return brentq(gap, window[-1][0], d, xtol=1e-15, rtol=1e-15), False
        window = [*window[-2:], (d, ud)]
        top = _local_top(u, start, sign, window) if len(window) == 3 else None
        if top is not None and top[1] >= energy - tol:
            if top[1] - energy <= tol:
                return top[0], True
            # the wall is on the near side of the refined top: bracket from the last sample
            # before it (U < energy at every sample so far)
            near = window[1][0] if window[1][0] < top[0] else window[0][0]
            return brentq(gap, near, top[0], xtol=1e-15, rtol=1e-15), False
    return math.inf, False


def first_top(u: Fn, start: float, sign: int, reach: float) -> float | None:
    """Value of the first local maximum of ``U`` beyond ``start`` in direction ``sign``."""
    window: list[tuple[float, float]] = []
    for d, ud in _samples(u, start, sign, reach):
        if np.isinf(ud):
            return None
        window = [*window[-2:], (d, ud)]
        top = _local_top(u, start, sign, window) if len(window) == 3 else None
        if top is not None:
            return top[1]
    return None
