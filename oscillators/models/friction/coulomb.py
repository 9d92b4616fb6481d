"""Coulomb friction, ``x'' + x = -c0 sgn(x')``, and its exact turning points (Eq. (5.19)).

The simulated system (:func:`coulomb`, a hybrid of two half-circle slips and a stick) and
the sequence of turning points from the energy balance (:func:`coulomb_turning_points`),
textbook Eqs. (5.15)-(5.19) and Figs. 5.9-5.10.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from oscillators.core import validate as val
from oscillators.models._terms import zeros_of
from oscillators.models.friction.hybrid import (
    HybridSystem,
    ModeSwitch,
    Rhs,
    within_edge,
)

__all__ = ["Coulomb", "CoulombSequence", "coulomb", "coulomb_turning_points"]

Array = np.ndarray


@dataclass(frozen=True, eq=False, repr=False)
class Coulomb(HybridSystem):
    """``x'' + x = -c0 sgn(x')`` with sticking for ``|x| <= c0`` (see :func:`coulomb`).

    Modes: ``"slip+"`` (``v > 0``, a half circle about ``-c0``), ``"slip-"`` (``v < 0``,
    about ``+c0``) and ``"stick"`` (rest, forever).

    Attributes
    ----------
    c0 : float
        ``f0/k``, the half-width of the sticky zone.

    Examples
    --------
    >>> from oscillators.models.friction import Coulomb, coulomb
    >>> s = coulomb(0.5)
    >>> isinstance(s, Coulomb), s.c0
    (True, 0.5)
    >>> tr = s.integrate((2.0, 0.0), 10.0)
    >>> tr.modes[0], tr.modes[-1], tr.message
    ('slip-', 'stick', 'came to rest in the sticky zone')
    """

    c0: float = 0.25

    def _initial_mode(self, x: float, v: float) -> str:
        if v > 0:
            return "slip+"
        if v < 0:
            return "slip-"
        if abs(x) <= self.c0:
            return "stick"
        return "slip-" if x > 0 else "slip+"

    def _rhs(self, mode: str) -> Rhs:
        centre = -self.c0 if mode == "slip+" else self.c0
        return lambda t, y: [y[1], centre - y[0]]

    def _events(self, mode: str) -> list[ModeSwitch]:
        return [("turn", lambda x, v: v, -1.0 if mode == "slip+" else 1.0)]

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        # a turning point on the edge of the sticky zone (up to integration error) sticks
        if within_edge(x, self.c0):
            return "stick", x, 0.0
        return self._initial_mode(x, 0.0), x, 0.0


def coulomb(f0_over_k: float = 0.25) -> Coulomb:
    """The mass-spring oscillator with Coulomb friction, textbook Eqs. (5.15)-(5.16).

    Dimensionless (``omega0 = 1``): ``x'' + x = -c0 sgn(x')`` while sliding, with
    ``c0 = f0/k``; at rest the friction force takes any value up to ``f0``, so the mass
    sticks where ``|x| <= c0`` (the sticky zone).

    Parameters
    ----------
    f0_over_k : float
        ``c0 = f0/k``, the half-width of the sticky zone, > 0.

    Examples
    --------
    >>> s = coulomb(0.25)
    >>> s.smooth, float(s.accel(1.0, 0.5)), float(s.accel(0.2, 0.0))
    (False, -1.25, 0.0)
    """
    c0 = val.positive("f0_over_k", f0_over_k)

    def accel(x: Array, v: Array) -> Array:
        # for vector-field plots only; integration goes mode by mode
        x, v = np.asarray(x, float), np.asarray(v, float)
        at_rest = np.where(np.abs(x) <= c0, 0.0, np.where(x > 0, c0 - x, -c0 - x))
        return np.where(v > 0, -x - c0, np.where(v < 0, -x + c0, at_rest)) + zeros_of(x, v)

    return Coulomb(
        name="Coulomb friction", accel=accel, params={"c0": c0},
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2,
        equation=rf"\ddot x + x = -{c0:g}\,\mathrm{{sgn}}(\dot x)", c0=c0,
    )


@dataclass
class CoulombSequence:
    """Turning points of the Coulomb oscillator released from rest (textbook Fig. 5.9/5.10).

    Attributes
    ----------
    turning_points : ndarray
        ``x_0, x_1, ..., x_n``; the last lies in the sticky zone ``|x| <= c0``.
    energies : ndarray
        ``k x_i^2 / 2`` at the turning points.
    centres : ndarray
        Centre of the half circle of swing ``i`` (from ``x_i`` to ``x_{i+1}``): ``-c0``
        for a swing to the right (``x' > 0``), ``+c0`` to the left.
    radii : ndarray
        ``|x_i| - c0``.
    slopes : ndarray
        Slope ``-/+ f0`` of the energy line ``E(x) = E_i - f0 |x - x_i|`` of swing ``i``.
    half_vibrations : int
        Number of swings.
    rest_position : float
        Where the mass sticks.
    times : ndarray
        Times of the turning points (each swing lasts ``pi`` with ``omega0 = 1``).
    c0, k : float
        Sticky half-width ``f0/k`` and stiffness (``f0 = k c0``).

    Examples
    --------
    >>> from oscillators.models.friction import coulomb_turning_points
    >>> seq = coulomb_turning_points(3.2, 0.5)
    >>> seq.centres.tolist(), [round(float(r), 12) for r in seq.radii]
    ([0.5, -0.5, 0.5], [2.7, 1.7, 0.7])
    >>> x, y = seq.half_circle(0, n=3)            # from x_0 = 3.2 through the lower half plane
    >>> [round(float(c), 12) for c in x], round(float(y[1]), 12)
    ([3.2, 0.5, -2.2], -2.7)
    """

    turning_points: Array
    energies: Array
    centres: Array
    radii: Array
    slopes: Array
    half_vibrations: int
    rest_position: float
    times: Array
    c0: float
    k: float

    def half_circle(self, i: int, n: int = 101) -> tuple[Array, Array]:
        """``(x, y)`` on the phase curve of swing ``i`` (``y = x'/omega0``)."""
        i = val.integer("i", i, 0)
        if i >= self.half_vibrations:
            raise ValueError(f"i must be < half_vibrations = {self.half_vibrations}, got {i}")
        c, r = self.centres[i], self.radii[i]
        # to the right (upper half plane) theta runs pi -> 0, to the left 0 -> -pi
        theta = np.linspace(np.pi, 0.0, n) if c < 0 else np.linspace(0.0, -np.pi, n)
        return c + r * np.cos(theta), r * np.sin(theta)

    def energy_line(self, i: int, x: Array) -> Array:
        """Total energy ``E_i - f0 |x - x_i|`` along swing ``i`` (textbook Eq. (5.19))."""
        i = val.integer("i", i, 0)
        if i >= self.half_vibrations:
            raise ValueError(f"i must be < half_vibrations = {self.half_vibrations}, got {i}")
        x = np.asarray(x, float)
        return self.energies[i] - self.k * self.c0 * np.abs(x - self.turning_points[i])


def coulomb_turning_points(x0: float, c0: float, *, k: float = 1.0) -> CoulombSequence:
    """The exact turning points of the Coulomb oscillator from the energy balance (5.19).

    Released from rest at ``x0``, each swing is a half circle about ``-/+ c0`` and ends at
    ``x_{i+1} = -(x_i - 2 c0)`` (for ``x_i > c0``) or ``-(x_i + 2 c0)`` (for
    ``x_i < -c0``): the amplitude drops by ``2 c0`` per swing and the energy by
    ``f0 |x_{i+1} - x_i|``, until ``|x_n| <= c0``, where the mass sticks.

    Parameters
    ----------
    x0 : float
        Release point (at rest).
    c0 : float
        ``f0/k``, > 0.
    k : float
        Stiffness, > 0 (it only scales the energies: ``E = k x^2 / 2``).

    Examples
    --------
    >>> seq = coulomb_turning_points(-3.3, 0.5)
    >>> [round(float(x), 12) for x in seq.turning_points], seq.half_vibrations
    ([-3.3, 2.3, -1.3, 0.3], 3)
    """
    x0 = val.finite("x0", x0)
    c0 = val.positive("c0", c0)
    k = val.positive("k", k)
    # each swing shortens the amplitude by 2 c0: about (|x0| - c0) / (2 c0) swings (and
    # for |x0| >> c0 / eps the recursion stalls, as 2 c0 - x rounds to -x)
    val.bounded_work("x0, c0", (abs(x0) - c0) / (2 * c0), "swings")
    xs = [x0]
    while not within_edge(xs[-1], c0):  # the rule of the simulation's stick mode
        xn = xs[-1]
        xs.append(2 * c0 - xn if xn > 0 else -2 * c0 - xn)
    x = np.array(xs)
    n = len(xs) - 1
    centres = np.where(x[:-1] > 0, c0, -c0)
    return CoulombSequence(
        turning_points=x, energies=0.5 * k * x**2, centres=centres,
        radii=np.abs(x[:-1]) - c0, slopes=np.where(x[:-1] < 0, -k * c0, k * c0),
        half_vibrations=n, rest_position=float(x[-1]), times=np.pi * np.arange(n + 1),
        c0=c0, k=k,
    )
