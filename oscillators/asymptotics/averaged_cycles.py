"""Limit cycles of the averaged equation: the positive zeros of ``a_eta`` and their stability."""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from oscillators.core import validate as val

__all__ = ["DEFAULT_A_MAX", "CycleAmplitude", "cycle_amplitudes"]


@dataclass(frozen=True)
class CycleAmplitude:
    """A limit cycle of the averaged equation: a positive zero of ``a_eta``.

    The items of ``AveragingResult.cycles`` and of ``AveragingResult.find_cycles(...)``.

    Attributes
    ----------
    amplitude : float
        The zero ``a*`` of ``a_eta``.
    slope : float
        ``a_eta'(a*)``.
    stable : bool
        True when ``slope < 0`` (nearby amplitudes are attracted).

    Examples
    --------
    >>> import oscillators as osc
    >>> (c,) = osc.averaging("(1 - x**2)*v").cycles         # van der Pol
    >>> round(c.amplitude, 12), round(c.slope, 12), c.stable
    (2.0, -1.0, True)
    """

    amplitude: float
    slope: float
    stable: bool


#: The upper end of the default search range ``(0, DEFAULT_A_MAX]``.
DEFAULT_A_MAX = 12.0


def cycle_amplitudes(
    rate: Callable[[np.ndarray], np.ndarray],
    slope: Callable[[np.ndarray], np.ndarray] | None,
    a_max: float = DEFAULT_A_MAX,
    *,
    a_min: float | None = None,
    samples: int = 600,
) -> tuple[CycleAmplitude, ...]:
    """The positive zeros of ``rate = a_eta`` in ``[a_min, a_max]``, in increasing order.

    Zeros are bracketed by sign changes of ``rate`` on ``samples`` equally spaced
    amplitudes and refined with ``brentq``; a zero where ``rate`` touches zero without
    changing sign (a semi-stable cycle) is not reported, and a ``rate`` that vanishes
    identically (a conservative ``f``) has no isolated cycles.

    Parameters
    ----------
    rate : callable
        ``a_eta`` at an array of amplitudes.
    slope : callable or None
        ``a_eta'`` at an array of amplitudes; None: central differences of ``rate``.
    a_max : float
        Upper end of the search, > 0.
    a_min : float, optional
        Lower end, ``0 < a_min < a_max``; default ``a_max * 1e-4``.
    samples : int
        Number of sample amplitudes (>= 10).

    Examples
    --------
    >>> from scipy.special import j0, j1
    >>> found = cycle_amplitudes(j1, j0, 12.0)              # textbook Exercise 5.8
    >>> [(round(c.amplitude, 5), c.stable) for c in found]
    [(3.83171, True), (7.01559, False), (10.17347, True)]
    """
    a_max = val.positive("a_max", a_max)
    a_min = a_max * 1e-4 if a_min is None else val.positive("a_min", a_min)
    if a_min >= a_max:
        raise ValueError(f"a_min must be < a_max, got {a_min} >= {a_max}")
    samples = val.integer("samples", samples, low=10)
    grid = np.linspace(a_min, a_max, samples)
    values = rate(grid)

    def scalar(s: float) -> float:
        return float(rate(np.array([s]))[0])

    def slope_at(amp: float) -> float:
        if slope is not None:
            return float(slope(np.array([amp]))[0])
        h = 1e-5 * max(1.0, amp)
        up, down = rate(np.array([amp + h, amp - h]))
        return float((up - down) / (2 * h))

    tol = 1e-12 * max(1.0, float(np.max(np.abs(values))))
    signs = np.where(np.abs(values) <= tol, 0.0, np.sign(values))
    nonzero = np.flatnonzero(signs)
    roots = [
        brentq(scalar, grid[i], grid[j], xtol=1e-13, rtol=1e-13)
        for i, j in itertools.pairwise(nonzero)
        if signs[i] != signs[j]
    ]
    cycles = []
    for r in sorted(roots):
        s = slope_at(r)
        cycles.append(CycleAmplitude(amplitude=r, slope=s, stable=s < 0))
    return tuple(cycles)
