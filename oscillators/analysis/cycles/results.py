"""What the limit-cycle functions return: the map, the cycle, the scan, and NoCycleError."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from oscillators.core.system import Trajectory

__all__ = []

Array = np.ndarray


class NoCycleError(ValueError):
    """No isolated periodic orbit was found where one was looked for."""


@dataclass
class ReturnMap:
    """One evaluation of the Poincaré map (see :func:`return_map`).

    Attributes
    ----------
    a : float
        The starting point on the section (``x`` for ``"v=0"``, ``v`` for ``"x=0"``).
    value : float
        The image ``P(a)`` (for ``half=True`` the mirrored half-turn image).
    derivative : float
        ``P'(a)`` from Liouville's formula.
    time : float
        The return time.
    log_jacobian : float
        ``int div f dt`` along the arc.
    half : bool
        Whether this is the half-turn map of an odd-symmetric system.
    """

    a: float
    value: float
    derivative: float
    time: float
    log_jacobian: float
    half: bool

    @property
    def displacement(self) -> float:
        """``P(a) - a``: positive where amplitudes grow."""
        return self.value - self.a


@dataclass
class LimitCycle:
    """A periodic orbit found by :func:`limit_cycle`.

    Attributes
    ----------
    period : float
        The period ``T``.
    amplitude : float
        The largest ``x`` on the orbit.
    multiplier : float
        The non-trivial Floquet multiplier ``exp(oint div f dt)`` (0.0 when it underflows;
        see ``log_multiplier``).
    log_multiplier : float
        ``oint div f dt``, the logarithm of ``multiplier`` (the characteristic exponent
        times ``T``).
    stable : bool
        ``log_multiplier < 0``: neighbouring orbits are attracted.
    orbit : Trajectory
        One period starting on the section, ``t`` in ``[0, period]``, with dense output
        ``orbit.sol(t)`` (valid for any ``t``, periodically continued).
    point : tuple of float
        The state ``(x, v)`` where the orbit crosses the section.
    x_range, v_range : tuple of float
        ``(min, max)`` of ``x`` and of ``v`` on the orbit (located by events).
    section : str
        ``"v=0"`` or ``"x=0"``.
    symmetric : bool
        Whether the half-turn map of an odd-symmetric system was used.
    method, coordinates : str
        The integrator and the coordinates (``"phase"`` or ``"lienard"``).
    iterations : int
        Number of map evaluations of the Newton iteration.
    residual : float
        ``|P(a) - a|`` at the last evaluation.
    success : bool
        Always True for a returned cycle (failures raise :class:`NoCycleError`).
    message : str
        How the iteration ended.
    """

    period: float
    amplitude: float
    multiplier: float
    log_multiplier: float
    stable: bool
    orbit: Trajectory
    point: tuple[float, float]
    x_range: tuple[float, float]
    v_range: tuple[float, float]
    section: str
    symmetric: bool
    method: str
    coordinates: str
    iterations: int
    residual: float
    success: bool = True
    message: str = ""


@dataclass
class CycleScan:
    """All limit cycles crossing an interval of the section (see :func:`limit_cycles`).

    Iterating (or indexing) gives the cycles, ordered by their section point.

    Attributes
    ----------
    cycles : list of LimitCycle
        The cycles found, in increasing order of ``a``.
    a : ndarray
        The grid of section points that was scanned.
    displacement : ndarray
        ``P(a) - a`` on the grid (NaN where the orbit did not return).
    half : bool
        Whether ``P`` is the half-turn map.
    """

    cycles: list[LimitCycle]
    a: Array
    displacement: Array
    half: bool

    def __iter__(self) -> Iterator[LimitCycle]:
        return iter(self.cycles)

    def __len__(self) -> int:
        return len(self.cycles)

    def __getitem__(self, i: int) -> LimitCycle:
        return self.cycles[i]

    @property
    def amplitudes(self) -> list[float]:
        """The amplitudes of the cycles."""
        return [c.amplitude for c in self.cycles]
