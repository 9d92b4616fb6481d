"""Friction on a moving belt or shaft: the stick-slip oscillator and Froude's pendulum.

``x'' + 2 delta x' + g(x) = r(x' - v0)`` as a hybrid system (:class:`BeltFriction`: slip
below and above the belt speed, and sticking to the belt), the textbook friction law
(:func:`friction_law`, Fig. 5.14), the equilibrium and its stability, and the two textbook
instances :func:`stick_slip` (Eqs. (5.25)-(5.26)) and :func:`froude_pendulum` (Example 5.8,
Exercise 5.7).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from oscillators.core import validate as val
from oscillators.models._terms import zeros_of
from oscillators.models.friction.belt_friction_law import (
    friction_branches,
    r_minus,
    r_plus,
)
from oscillators.models.friction.hybrid import HybridSystem, ModeSwitch, Rhs

__all__ = [
    "BeltEquilibrium",
    "BeltFriction",
    "froude_pendulum",
    "stick_slip",
]

Array = np.ndarray


@dataclass
class BeltEquilibrium:
    """The equilibrium of a belt-friction oscillator and its linear stability.

    Attributes
    ----------
    x : float
        Position (velocity 0): ``g(x) = r(-v0)``.
    jacobian : ndarray
        ``[[0, 1], [-g'(x), r'(-v0) - 2 delta]]``.
    eigenvalues : ndarray
        Of the Jacobian.
    kind : str
        ``"unstable focus"``, ``"stable focus"``, ``"unstable node"``, ``"stable node"``,
        ``"centre"`` or ``"saddle"``.
    self_excited : bool
        ``r'(-v0) > 2 delta``: small vibrations grow.
    dr : float
        ``r'(-v0)``, the slope of the friction law at the equilibrium.

    Examples
    --------
    >>> from oscillators.models.friction import stick_slip
    >>> eq = stick_slip(v0=0.5, delta=0.01).fixed_point()
    >>> eq.x, eq.dr, eq.jacobian.tolist()
    (0.625, 0.5, [[0.0, 1.0], [-1.0, 0.48]])
    >>> eq.kind, eq.self_excited                  # r'(-v0) = 0.5 > 2 delta = 0.02
    ('unstable focus', True)
    """

    x: float
    jacobian: Array
    eigenvalues: Array
    kind: str
    self_excited: bool
    dr: float


def _classify(ev: Array) -> str:
    re = ev.real
    if np.all(np.abs(ev.imag) > 0):
        if abs(re[0]) < 1e-14:
            return "centre"
        return "unstable focus" if re[0] > 0 else "stable focus"
    if re[0] * re[1] < 0:
        return "saddle"
    return "unstable node" if re.max() > 0 else "stable node"


@dataclass(frozen=True, eq=False, repr=False)
class BeltFriction(HybridSystem):
    """``x'' + 2 delta x' + g(x) = r(x' - v0)`` on a belt or shaft moving at ``v0``.

    ``g(x) = x`` for the stick-slip oscillator (textbook Eq. (5.25)),
    ``omega0^2 sin x`` for Froude's pendulum (Exercise 5.7). Modes: ``"slip-"``
    (``v < v0``), ``"slip+"`` (``v > v0``) and ``"stick"`` (``v = v0`` exactly, ``x``
    growing linearly), which lasts while the friction needed, ``g(x) + 2 delta v0``, stays
    within ``[-r0, r0]``. See :func:`stick_slip` and :func:`froude_pendulum`.

    Attributes
    ----------
    v0, delta, r0, omega0 : float
        Belt speed, damping ratio, static friction threshold and (for the pendulum) the
        small-oscillation frequency.
    restoring : {"linear", "sine"}
        ``g(x) = x`` or ``omega0^2 sin x``.
    r_minus, r_plus : callable
        The friction law's branches for relative velocity ``< 0`` and ``> 0``.
    dr_minus : callable or None
        The derivative of ``r_minus``, when known.

    Examples
    --------
    >>> from oscillators.models.friction import BeltFriction, stick_slip
    >>> s = stick_slip()
    >>> isinstance(s, BeltFriction), s.restoring, s.detachment_point
    (True, 'linear', (0.99, 0.5))
    >>> tr = s.integrate((0.0, 0.5), 10.0)        # on the belt, inside the sticky segment
    >>> tr.modes[0], sorted(set(tr.modes))
    ('stick', ['slip-', 'stick'])
    """

    v0: float = 0.5
    delta: float = 0.01
    r0: float = 1.0
    omega0: float = 1.0
    restoring: str = "linear"
    r_minus: Callable[[float], float] = r_minus
    r_plus: Callable[[float], float] = r_plus
    dr_minus: Callable[[float], float] | None = None

    # restoring force and the friction needed to stick
    def g(self, x: float) -> float:
        """The restoring force ``g(x)``."""
        return x if self.restoring == "linear" else self.omega0**2 * math.sin(x)

    def dg(self, x: float) -> float:
        """``g'(x)``."""
        return 1.0 if self.restoring == "linear" else self.omega0**2 * math.cos(x)

    def _required(self, x: float) -> float:
        return self.g(x) + 2 * self.delta * self.v0

    def _ginv(self, value: float, what: str) -> float:
        if self.restoring == "linear":
            return value
        s = value / self.omega0**2
        if abs(s) > 1:
            raise ValueError(f"no {what}: |{value:g}| exceeds omega0^2 = {self.omega0**2:g}")
        return math.asin(s)

    # textbook quantities
    def fixed_point(self) -> BeltEquilibrium:
        """The equilibrium ``x0`` with ``g(x0) = r(-v0)`` and its linear stability."""
        x0 = self._ginv(self.r_minus(-self.v0), "equilibrium: the friction at rest")
        if self.dr_minus is not None:
            dr = float(self.dr_minus(-self.v0))
        else:
            h = 1e-5 * self.v0
            dr = (self.r_minus(-self.v0 + h) - self.r_minus(-self.v0 - h)) / (2 * h)
        jac = np.array([[0.0, 1.0], [-self.dg(x0), dr - 2 * self.delta]])
        ev = np.linalg.eigvals(jac)
        ev = ev[np.argsort(ev.imag)]
        return BeltEquilibrium(x=x0, jacobian=jac, eigenvalues=ev, kind=_classify(ev),
                               self_excited=dr > 2 * self.delta, dr=dr)

    @property
    def slope_jump(self) -> float:
        """Jump of the phase-curve slope ``dy/dx`` across ``y = v0``: ``(r(0+) - r(0-))/v0``."""
        return (self.r_plus(0.0) - self.r_minus(0.0)) / self.v0

    @property
    def sticky_segment(self) -> tuple[float, float | None]:
        """``(x_A, x_C)``: where ``|g(x) + 2 delta v0| <= r0`` on the jump line.

        ``x_C`` is None when there is no detachment (Froude with ``r0 > omega0^2 + 2 delta
        v0``); for the pendulum the lower end is clipped at ``-pi/2``.
        """
        lo_val, hi_val = -self.r0 - 2 * self.delta * self.v0, self.r0 - 2 * self.delta * self.v0
        if self.restoring == "linear":
            return lo_val, hi_val
        w2 = self.omega0**2
        lo = math.asin(max(-1.0, lo_val / w2))
        hi = math.asin(hi_val / w2) if abs(hi_val) <= w2 else None
        return lo, hi

    @property
    def detachment_point(self) -> tuple[float, float] | None:
        """Point C ``(x_C, v0)`` where sticking ends, or None if it never does."""
        hi = self.sticky_segment[1]
        return None if hi is None else (hi, self.v0)

    # the modes
    def _initial_mode(self, x: float, v: float) -> str:
        if v < self.v0:
            return "slip-"
        if v > self.v0:
            return "slip+"
        h = self._required(x)
        if -self.r0 <= h <= self.r0:
            return "stick"
        return "slip-" if h > self.r0 else "slip+"

    def _rhs(self, mode: str) -> Rhs:
        r = self.r_minus if mode == "slip-" else self.r_plus
        v0, d2, g = self.v0, 2 * self.delta, self.g
        return lambda t, y: [y[1], r(y[1] - v0) - d2 * y[1] - g(y[0])]

    def _events(self, mode: str) -> list[ModeSwitch]:
        v0 = self.v0
        return [("belt", lambda x, v: v - v0, 1.0 if mode == "slip-" else -1.0)]

    def _transition(self, mode: str, label: str, x: float, v: float) -> tuple[str, float, float]:
        h = self._required(x)
        if -self.r0 <= h <= self.r0:
            return "stick", x, self.v0
        if h > self.r0:
            return "slip-", x, self.v0
        return "slip+", x, self.v0

    def _stick_velocity(self) -> float:
        return self.v0

    def _stick_exit(self, x: float) -> tuple[float, str, float, float] | None:
        v0, r0 = self.v0, self.r0
        lo_val, hi_val = -r0 - 2 * self.delta * v0, r0 - 2 * self.delta * v0
        if self.restoring == "linear":
            xe = max(x, hi_val)
            return (xe - x) / v0, "slip-", xe, v0
        w2, two_pi = self.omega0**2, 2 * math.pi
        cands: list[tuple[float, str]] = []
        if abs(hi_val) <= w2:  # sin rises through hi_val/w2 (cos >= 0)
            base = math.asin(hi_val / w2)
            k = math.ceil((x - base) / two_pi - 1e-12)
            cands.append((base + k * two_pi, "slip-"))
        if abs(lo_val) <= w2:  # sin falls through lo_val/w2 (cos <= 0)
            base = math.pi - math.asin(lo_val / w2)
            k = math.ceil((x - base) / two_pi - 1e-12)
            cands.append((base + k * two_pi, "slip+"))
        if not cands:
            return None
        xe, new = min(cands)
        xe = max(xe, x)
        return (xe - x) / v0, new, xe, v0

    def forever_message(self) -> str:
        return (f"sticks and moves with the {'belt' if self.restoring == 'linear' else 'shaft'} "
                f"forever: r0 = {self.r0:g} > omega0^2 + 2 delta v0 = "
                f"{self.omega0**2 + 2 * self.delta * self.v0:g}, no detachment point")


def _belt_system(
    name: str, restoring: str, v0: float, delta: float, r: Any, r0: float, omega0: float,
    rname: str,
) -> BeltFriction:
    v0 = val.in_range("v0", v0, 0.0, val.MAX_MAGNITUDE, low_open=True)
    delta = val.nonnegative("delta", delta)
    r0 = val.positive("r0", r0)
    omega0 = val.rate("omega0", omega0)
    rm, rp, drm = friction_branches(r, rname)
    try:
        r_at_zero = rm(0.0), rp(0.0)
    except Exception as exc:  # any failure of the caller's law
        raise ValueError(f"the friction law {rname} raised {type(exc).__name__} ({exc}) at "
                         "zero relative velocity; it must return a finite number") from exc
    if not all(math.isfinite(q) for q in r_at_zero):
        raise ValueError(f"{rname} must be finite next to zero relative velocity")
    if rm(0.0) > r0 * (1 + 1e-12) or rp(0.0) < -r0 * (1 + 1e-12):
        raise ValueError(f"{rname}(0-) and -{rname}(0+) must not exceed the static threshold "
                         f"r0 = {r0:g} (got {rm(0.0):g}, {-rp(0.0):g})")
    w2 = omega0**2
    g = (lambda x: np.asarray(x, float)) if restoring == "linear" else (
        lambda x: w2 * np.sin(np.asarray(x, float)))
    rm_v, rp_v = np.vectorize(rm, otypes=[float]), np.vectorize(rp, otypes=[float])

    def accel(x: Array, v: Array) -> Array:
        # for vector-field plots only; integration goes mode by mode
        x, v = np.asarray(x, float), np.asarray(v, float)
        vr = v - v0
        need = g(x) + 2 * delta * v0
        at_belt = np.where(np.abs(need) <= r0, 0.0, np.where(need > 0, r0 - need, -r0 - need))
        slip = np.where(vr < 0, rm_v(np.minimum(vr, 0.0)), rp_v(np.maximum(vr, 0.0)))
        return np.where(vr == 0, at_belt, slip - 2 * delta * v - g(x)) + zeros_of(x, v)

    coord = "x" if restoring == "linear" else r"\varphi"
    gtex = "x" if restoring == "linear" else rf"{w2:g}\sin\varphi"
    return BeltFriction(
        name=name, accel=accel, params={"v0": v0, "delta": delta, "r0": r0, "omega0": omega0},
        potential=(lambda x: 0.5 * np.asarray(x, float) ** 2) if restoring == "linear" else (
            lambda x: w2 * (1 - np.cos(x))),
        equation=(rf"\ddot {coord} + {2 * delta:g}\,\dot {coord} + {gtex}"
                  rf" = r(\dot {coord} - {v0:g})"),
        coordinate=coord, angle=restoring != "linear",
        v0=v0, delta=delta, r0=r0, omega0=omega0, restoring=restoring,
        r_minus=rm, r_plus=rp, dr_minus=drm,
    )


def stick_slip(
    v0: float = 0.5, delta: float = 0.01, r: Any = None, r0: float = 1.0
) -> BeltFriction:
    """The stick-slip oscillator on a treadmill belt, textbook Eqs. (5.25)-(5.26).

    ``x'' + 2 delta x' + x = r(x' - v0)``: the belt moves at ``v0``, ``r`` is the friction
    force against the relative velocity and ``r0`` the static threshold.

    Parameters
    ----------
    v0 : float
        Belt speed, > 0 (textbook 0.5).
    delta : float
        Lehr's damping ratio of the air resistance, >= 0 (textbook 0.01).
    r : None, callable or (callable, callable)
        Friction law: None for the textbook's (see :func:`friction_law`); a callable of
        the relative velocity; or its two smooth branches (``v < 0``, ``v > 0``).
    r0 : float
        Static friction threshold, > 0, not below ``r(0-)`` and ``-r(0+)`` (textbook 1).

    Examples
    --------
    >>> s = stick_slip()
    >>> fp = s.fixed_point()
    >>> fp.x, fp.dr, fp.kind, s.slope_jump, s.sticky_segment
    (0.625, 0.5, 'unstable focus', -4.0, (-1.01, 0.99))
    """
    return _belt_system("stick-slip", "linear", v0, delta, r, r0, 1.0, "r")


def froude_pendulum(
    v0: float = 0.5, delta: float = 0.01, omega0: float = 2.0, m_r: Any = None, r0: float = 1.0
) -> BeltFriction:
    """Froude's pendulum on a rotating shaft, textbook Example 5.8 and Exercise 5.7.

    ``phi'' + 2 delta phi' + omega0^2 sin(phi) = m_r(phi' - v0)``, on the same machinery as
    :func:`stick_slip`. It sticks on ``asin((-r0 - 2 delta v0)/omega0^2) < phi <
    asin((r0 - 2 delta v0)/omega0^2)`` and detaches only if ``r0 <= omega0^2 + 2 delta
    v0``; otherwise, once stuck, it turns with the shaft for ever (``integrate`` says so in
    its message).

    Parameters
    ----------
    v0, delta, r0 : float
        Shaft speed (> 0), damping ratio (>= 0) and static threshold (> 0).
    omega0 : float
        Small-oscillation frequency, > 0. The default 2 keeps the cycle at small angles; with
        ``omega0^2`` close to ``r0`` the slip from C can swing past ``pi/2`` and stick again
        in the second sticky interval near ``pi`` (then the cycle includes a full turn with
        the shaft).
    m_r : None, callable or (callable, callable)
        Friction moment against the relative angular velocity (None: the textbook's law).

    Examples
    --------
    >>> s = froude_pendulum()
    >>> fp = s.fixed_point()
    >>> round(fp.x, 6), fp.kind, round(s.detachment_point[0], 6)
    (0.156893, 'unstable focus', 0.250099)
    >>> froude_pendulum(r0=4.5).detachment_point is None     # r0 > omega0^2 + 2 delta v0
    True
    """
    return _belt_system("Froude's pendulum", "sine", v0, delta, m_r, r0, omega0, "m_r")
