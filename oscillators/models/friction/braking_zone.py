"""A spring braked only inside the zone ``|x| <= w`` (textbook Exercise 5.5).

The simulated system (:func:`braking_zone`), its exact turning points from the energy
balance piece by piece (:func:`braking_zone_turning_points`) and the closed-form count of
swings (:func:`braking_zone_half_vibrations`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from oscillators.core import validate as val
from oscillators.models._terms import zeros_of
from oscillators.models.friction.hybrid import (
    EDGE_RTOL,
    HybridSystem,
    ModeSwitch,
    Rhs,
    within_edge,
)

__all__ = [
    "BrakingSequence",
    "BrakingZone",
    "braking_zone",
    "braking_zone_half_vibrations",
    "braking_zone_turning_points",
]

Array = np.ndarray


@dataclass(frozen=True, eq=False, repr=False)
class BrakingZone(HybridSystem):
    """``m x'' + k x = f_r`` with a braking force ``f`` only in ``|x| <= w`` (Exercise 5.5).

    Modes: ``"free"`` (``|x| > w``), ``"brake+"`` / ``"brake-"`` (in the zone, moving right /
    left) and ``"stick"`` (at rest in the zone with ``k |x| <= f``).

    Attributes
    ----------
    k, f, half_width, mass : float
        Stiffness, braking force, half-width ``w`` of the zone and mass.

    Examples
    --------
    >>> from oscillators.models.friction import braking_zone
    >>> s = braking_zone()
    >>> tr = s.integrate((-3.0, 0.0), 20.0)
    >>> sorted(set(tr.modes))
    ['brake+', 'brake-', 'free', 'stick']
    >>> s.turning_points(-3.0).half_vibrations
    5
    """

    k: float = 2.0
    f: float = 1.0
    half_width: float = 1.0
    mass: float = 1.0

    def turning_points(self, x0: float) -> BrakingSequence:
        """The exact sequence from rest at ``x0`` (see :func:`braking_zone_turning_points`)."""
        return braking_zone_turning_points(x0, k=self.k, f=self.f, half_width=self.half_width)

    def _at_rest(self, x: float) -> str:
        w = self.half_width
        if _sticks(x, self.k, self.f, w):
            return "stick"
        if abs(x) > w:
            return "free"
        return "brake-" if x > 0 else "brake+"

    def _initial_mode(self, x: float, v: float) -> str:
        if v == 0:
            return self._at_rest(x)
        if abs(x) > self.half_width:
            return "free"
        return "brake+" if v > 0 else "brake-"

    def _rhs(self, mode: str) -> Rhs:
        k, m = self.k, self.mass
        push = {"free": 0.0, "brake+": -self.f, "brake-": self.f}[mode]
        return lambda t, y: [y[1], (push - k * y[0]) / m]

    def _events(self, mode: str) -> list[ModeSwitch]:
        w = self.half_width
        if mode == "free":
            return [("enter", lambda x, v: x - w, -1.0), ("enter", lambda x, v: x + w, 1.0)]
        if mode == "brake+":
            return [("exit", lambda x, v: x - w, 1.0), ("turn", lambda x, v: v, -1.0)]
        return [("exit", lambda x, v: x + w, -1.0), ("turn", lambda x, v: v, 1.0)]

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        w = self.half_width
        if label == "enter":
            return ("brake+" if v > 0 else "brake-"), math.copysign(w, x), v
        if label == "exit":
            xe = math.copysign(w, x)
            if abs(v) <= 1e-9 * math.sqrt(self.k / self.mass) * w:  # turning on the boundary
                return self._at_rest(xe), xe, 0.0
            return "free", xe, v
        return self._at_rest(x), x, 0.0


def braking_zone(
    k: float = 2.0, f: float = 1.0, half_width: float = 1.0, *, mass: float = 1.0
) -> BrakingZone:
    """A linear spring braked by a constant force only inside ``|x| <= half_width``.

    Textbook Exercise 5.5 (units N, cm): ``k = 2 N/cm``, ``f = 1 N``, zone ``|x| <= 1 cm``.
    Outside the zone the motion is free; inside, the force ``f`` opposes the motion and,
    at rest, holds the mass where ``k |x| <= f``.

    Parameters
    ----------
    k, f, half_width, mass : float
        Stiffness, braking force, half-width of the zone and mass, all > 0 (the mass only
        sets the time scale ``sqrt(m/k)``).

    Examples
    --------
    >>> s = braking_zone()
    >>> tr = s.integrate((-3.0, 0.0), 20.0)
    >>> [round(float(x) ** 2, 6) for x in tr.event_states["turning"][:4, 0]]
    [7.0, 5.0, 3.0, 1.0]
    >>> tr.modes[-1], abs(round(float(tr.x[-1]), 6))
    ('stick', 0.0)
    """
    k = val.positive("k", k)
    f = val.positive("f", f)
    w = val.positive("half_width", half_width)
    m = val.positive("mass", mass)

    def accel(x: Array, v: Array) -> Array:
        # for vector-field plots only; integration goes mode by mode
        x, v = np.asarray(x, float), np.asarray(v, float)
        inside = np.abs(x) <= w
        brake = np.where(v > 0, -f, np.where(v < 0, f, np.clip(k * x, -f, f)))
        return (-k * x + np.where(inside, brake, 0.0)) / m + zeros_of(x, v)

    return BrakingZone(
        name="braking zone", accel=accel, params={"k": k, "f": f, "half_width": w, "mass": m},
        potential=lambda x: 0.5 * k / m * np.asarray(x, float) ** 2,
        equation=rf"{m:g}\,\ddot x + {k:g}\,x = f_r,\ |f_r| = {f:g}\ \mathrm{{for}}\ |x| \le {w:g}",
        k=k, f=f, half_width=w, mass=m,
    )


@dataclass
class BrakingSequence:
    """Turning points of the braking-zone oscillator released from rest (Exercise 5.5).

    Attributes
    ----------
    turning_points : ndarray
        ``x_0`` (release), the turning points, and last the rest position.
    energies : ndarray
        ``k x^2 / 2`` at those points (the total energy there, the mass being at rest).
    half_vibrations : int
        Number of swings between successive rests (the last one ends at rest).
    rest_position : float
        Where the mass finally sticks (``|x| <= f/k`` inside the zone).
    zone_crossings : int
        Number of complete crossings of the zone (each costs ``2 f w`` of energy).
    sticky_zone : tuple of float
        ``(-min(f/k, w), min(f/k, w))``.

    Examples
    --------
    >>> from oscillators.models.friction import braking_zone_turning_points
    >>> seq = braking_zone_turning_points(-3.0, k=2.0, f=1.0, half_width=1.0)
    >>> seq.half_vibrations, seq.zone_crossings, seq.sticky_zone, seq.rest_position
    (5, 4, (-0.5, 0.5), 0.0)
    """

    turning_points: Array
    energies: Array
    half_vibrations: int
    rest_position: float
    zone_crossings: int
    sticky_zone: tuple[float, float]


def _sticks(x: float, k: float, f: float, w: float) -> bool:
    """At rest at ``x``: inside the zone, where the brake can hold the spring force."""
    return within_edge(x, w) and within_edge(k * x, f)


def _crosses(e0: float, n: int, k: float, f: float, w: float) -> bool:
    """Whether the ``n``-th complete crossing of the zone happens: from rest with energy
    ``e0`` outside it, ``n`` crossings (``2 f w`` each) leave at least the energy of the
    edge, up to the rule of :func:`within_edge`."""
    return e0 - 2 * n * f * w >= 0.5 * k * (w * (1 - EDGE_RTOL)) ** 2


def _next_turning_point(x: float, k: float, f: float, w: float) -> float:
    """From rest at ``x`` (which does not stick), the next point where ``v = 0``.

    The path toward the other side is cut into pieces with constant friction (0 outside
    the zone, ``f`` inside); on each the kinetic energy ``K`` is a quadratic in the
    distance ``tau`` travelled: ``K = K_p - (k p s + phi) tau - k tau^2 / 2``.
    """
    s = -1.0 if x > 0 else 1.0
    bounds = [b for b in (-s * w, s * w) if s * (b - x) > 0] + [s * math.inf]
    p, K = x, 0.0
    for q in bounds:
        phi = 0.0 if math.isinf(q) or abs(0.5 * (p + q)) > w else f
        b = k * p * s + phi
        disc = b * b + 2 * k * K
        tau = (-b + math.sqrt(disc)) / k if disc > 0 else 0.0
        if K == 0.0:
            tau = max(0.0, -2 * b / k)
        if tau <= s * (q - p):
            return p + s * tau
        K = K - b * s * (q - p) - 0.5 * k * (q - p) ** 2
        p = q
    raise AssertionError("unreachable: the last piece is unbounded")  # pragma: no cover


def braking_zone_turning_points(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0
) -> BrakingSequence:
    """The exact turning points of the braking-zone oscillator (textbook Exercise 5.5).

    Energy is conserved outside the zone and drops by ``f`` per unit of path inside it, so
    a complete crossing costs ``2 f w``. Each swing is followed piece by piece (free /
    braked) from the energy balance; a turning point inside the zone with ``k |x| <= f`` is
    the final rest.

    Parameters
    ----------
    x0 : float
        Release point (at rest), default -3 (cm).
    k, f, half_width : float
        Stiffness (2 N/cm), braking force (1 N) and zone half-width (1 cm), > 0.

    Examples
    --------
    >>> seq = braking_zone_turning_points()
    >>> [round(float(x) ** 2, 9) for x in seq.turning_points]
    [9.0, 7.0, 5.0, 3.0, 1.0, 0.0]
    >>> [round(float(e), 9) for e in seq.energies], seq.half_vibrations, seq.rest_position
    ([9.0, 7.0, 5.0, 3.0, 1.0, 0.0], 5, 0.0)
    """
    x0 = val.finite("x0", x0)
    k, f, w = val.positive("k", k), val.positive("f", f), val.positive("half_width", half_width)
    val.bounded_work("x0, k, f, half_width", _swings_estimate(x0, k, f, w), "swings")
    xs, crossings = [x0], 0
    e0 = 0.5 * k * x0 * x0
    while not _sticks(xs[-1], k, f, w):
        x = xs[-1]
        if abs(x) >= w and _crosses(e0, crossings + 1, k, f, w):
            # a complete crossing costs exactly 2 f w: the turning point follows from the
            # energy E0 - 2 n f w, computed afresh each time (no rounding drift over many
            # swings), and lands on the far edge when that energy is the edge's
            crossings += 1
            energy = e0 - 2 * crossings * f * w
            xn = -math.copysign(max(math.sqrt(2 * max(energy, 0.0) / k), w), x)
        else:
            xn = _next_turning_point(x, k, f, w)
        xn = 0.0 if abs(xn) < 1e-15 * max(1.0, abs(x0)) else xn
        xs.append(xn)
        if len(xs) > 10_000_000:  # pragma: no cover - guarded by the energy loss per swing
            raise RuntimeError("too many swings")
    x = np.array(xs)
    c = min(f / k, w)
    return BrakingSequence(
        turning_points=x, energies=0.5 * k * x**2, half_vibrations=len(xs) - 1,
        rest_position=float(x[-1]), zone_crossings=crossings, sticky_zone=(-c, c),
    )


def _swings_estimate(x0: float, k: float, f: float, w: float) -> float:
    """An upper estimate of the number of swings from ``x0`` (inf if it overflows)."""
    with np.errstate(over="ignore"):
        a = np.float64(abs(x0))
        return float(0.5 * k * a * a / (2 * f * w) + a * k / (2 * f) + 1.0)


def braking_zone_half_vibrations(
    x0: float = -3.0, *, k: float = 2.0, f: float = 1.0, half_width: float = 1.0
) -> int:
    """The number of swings of the braking-zone oscillator, by a closed-form rule.

    With ``E0 = k x0^2 / 2``, ``w`` the half-width and ``c = f/k``:

    1. a complete crossing of the zone costs ``2 f w``; the mass gets through as long as
       it keeps at least ``k w^2 / 2`` at the far edge, so for ``|x0| >= w`` there are
       ``N = floor((E0 - k w^2 / 2) / (2 f w))`` complete crossings;
    2. the next swing ends inside the zone, at signed distance
       ``d = (-f + sqrt(f^2 + 2 k (E_N - f w))) / k`` past the centre, with
       ``E_N = E0 - 2 N f w`` (the root of ``k d^2 / 2 + f (d + w) = E_N``);
    3. inside the zone the motion is a Coulomb oscillator: each further swing shortens the
       amplitude by ``2 c`` until it is ``<= c``: ``ceil((|d| - c) / (2 c))`` more swings.

    The count is ``N + 1 + max(0, ceil((|d| - c) / (2 c)))`` (the same rule from rest
    inside the zone, with ``N = 0`` and ``d = |x0|``, without the ``+ 1``), except that
    when the ``N``-th turning point falls exactly on the edge (``E_N = k w^2 / 2``) and the
    edge holds (``k w <= f``) the mass stays there after ``N`` swings. For the textbook
    data: ``N = 4``, the 4th turning point is the edge ``x = -1`` but ``k w = 2 > f = 1``,
    ``d = 0``: 5 swings.

    Examples
    --------
    >>> braking_zone_half_vibrations(-3.0), braking_zone_half_vibrations(-10.0)
    (5, 51)
    """
    x0 = val.finite("x0", x0)
    k, f, w = val.positive("k", k), val.positive("f", f), val.positive("half_width", half_width)
    # beyond 1e15 swings the count is no longer exact in floating point
    val.bounded_work("x0, k, f, half_width", _swings_estimate(x0, k, f, w), "swings",
                     limit=10**15)
    c = f / k
    a = abs(x0)

    def coulomb_swings(d: float) -> int:
        return 0 if abs(d) <= c else math.ceil((abs(d) - c) / (2 * c) - 1e-12)

    if a <= w:
        return coulomb_swings(a)
    e0 = 0.5 * k * a * a
    n = max(0, math.floor((e0 - 0.5 * k * w * w) / (2 * f * w)))
    while n > 0 and not _crosses(e0, n, k, f, w):  # the same rule as the sequence
        n -= 1
    while _crosses(e0, n + 1, k, f, w):
        n += 1
    en = e0 - 2 * n * f * w
    if n > 0 and _sticks(math.sqrt(2 * max(en, 0.0) / k), k, f, w):
        return n  # the N-th turning point is on the edge of the zone, and the edge holds
    d = (-f + math.sqrt(max(0.0, f * f + 2 * k * (en - f * w)))) / k
    return n + 1 + coulomb_swings(d)
