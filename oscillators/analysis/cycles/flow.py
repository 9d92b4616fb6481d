"""One evaluation of the return map: integrate from the section to the next (half-)return."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.polynomial import Polynomial

from oscillators.analysis.cycles.coordinates import _Coords, _LienardCoords
from oscillators.core.crossing import IntegrationStopped, integrate_to_crossing
from oscillators.core.system import System

__all__ = []

Array = np.ndarray


@dataclass
class _Flow:
    """What an evaluation of the return map needs: system, section, integrator, coordinates."""

    system: System
    coords: str
    method: str
    rtol: float
    atol: float
    center: float
    section: str
    escape: float
    lienard: tuple[Polynomial, Polynomial | None] | None = None
    phase: _Coords = field(init=False)
    lien: _LienardCoords | None = field(init=False, default=None)

    def __post_init__(self) -> None:
        self.phase = _Coords(self.system)
        if self.coords == "lienard" and self.lienard is not None:
            self.lien = _LienardCoords(self.system, *self.lienard)

    def coords_for(self, a: float) -> _Coords:
        """Liénard coordinates where preferred and accurate from this start, else phase."""
        if self.lien is None:
            return self.phase
        x = a if self.section == "v=0" else self.center
        k = 0.1 if self.method == "LSODA" else 1.0
        return self.lien if self.lien.resolves(x, k * self.rtol) else self.phase

    def transversal(self, x: float, v: float) -> float:
        """The vector field's component across the section (``f x tau``)."""
        if self.section == "v=0":
            return -float(self.system.accel(x, 0.0))
        return float(v)

    def point(self, a: float) -> tuple[float, float]:
        return (a, 0.0) if self.section == "v=0" else (self.center, a)

    def param(self, x: float, v: float, half: bool) -> float:
        if self.section == "v=0":
            return 2 * self.center - x if half else x
        return -v if half else v

    # integration
    def run(self, a: float, half: bool, t_max: float | None, dense: bool = False) -> _Arc:
        """Integrate from the section point ``a`` to the next (half-)return.

        ``t_max`` bounds each stage; None scales with the amplitude (the slow branches of a
        relaxation oscillation take a time growing like ``mu a^2``).
        """
        if t_max is None:
            size = max(1.0, abs(a - self.center) if self.section == "v=0" else 1.0)
            t_max = 50.0 * (2 * math.pi + 2.0 * max(1.0, float(self.system.stiffness)) * size**2)
        cs = self.coords_for(a)
        x0, v0 = self.point(a)
        z0 = cs.to_z(x0, v0)
        # first stage: to the opposite crossing; second stage (full map): back again
        d1 = 1.0 if self.section == "v=0" else -1.0
        stages = [d1] if half else [d1, -d1]

        vz, c, big = cs.scalar_v(), self.center, self.escape

        def esc(z: Array) -> bool:
            return abs(z.item(0) - c) + abs(vz(z)) > big

        # LSODA's global error is looser than its tolerance: run it ten times tighter
        k = 0.1 if self.method == "LSODA" else 1.0
        rtol, atol = max(k * self.rtol, 3e-14), k * self.atol
        pieces, t0, nfev = [], 0.0, 0
        # Each stage starts on the section and leaves it against the crossing direction d;
        # for a short guard time the event is held on that side, so that rounding in the
        # section value (w - F(x) in Liénard coordinates) cannot fake a crossing at t0.
        guard = 1e-9 * (2 * math.pi + float(self.system.stiffness))
        for d in stages:
            side = -d * 1e-300

            if self.section == "v=0":

                def sec(t: float, z: Array, d: float = d, start: float = t0,
                        side: float = side) -> float:
                    val = vz(z)
                    if t - start < guard:
                        return min(val, side) if d > 0 else max(val, side)
                    return val
            else:

                def sec(t: float, z: Array, d: float = d, start: float = t0,
                        side: float = side) -> float:
                    val = z.item(0) - c
                    if t - start < guard:
                        return min(val, side) if d > 0 else max(val, side)
                    return val

            try:
                piece = integrate_to_crossing(
                    self.method, cs.rhs, t0, z0, t0 + t_max, section=sec, direction=d,
                    rtol=rtol, atol=atol, jac=cs.jac, escaped=esc, dense=dense)
            except IntegrationStopped as exc:
                raise _NoReturn({
                    "failed": str(exc),
                    "escaped": f"the orbit from a = {a:.6g} escaped (|x| + |v| > {big:.3g})",
                    "time": f"the orbit from a = {a:.6g} did not return to the section within "
                            f"t = {t_max:.4g} (it may tend to an equilibrium)",
                }[exc.reason]) from None
            nfev += piece.nfev
            pieces.append(piece)
            t0, z0 = piece.t_cross, piece.y_cross
        x1, v1 = float(z0[0]), float(cs.v_of(z0))
        if self.section == "v=0":
            v1 = 0.0
        else:
            x1 = self.center
        q = float(z0[2])
        value = self.param(x1, v1, half)
        sign = -1.0 if half else 1.0
        phi0, phi1 = self.transversal(x0, v0), self.transversal(x1, v1)
        if phi0 == 0.0 or phi1 == 0.0:
            raise _NoReturn(f"the orbit from a = {a:.6g} touches the section tangentially")
        log_ratio = q + math.log(abs(phi0)) - math.log(abs(phi1))
        deriv = sign * math.copysign(1.0, phi0 * phi1) * math.exp(min(log_ratio, 700.0))
        return _Arc(a, value, deriv, t0, q, half, pieces, (x1, v1), nfev, cs)


class _NoReturn(Exception):
    """The orbit did not come back to the section."""


@dataclass
class _Arc:
    a: float
    value: float
    derivative: float
    time: float
    q: float
    half: bool
    pieces: list[Any]
    end: tuple[float, float]
    nfev: int
    coords: _Coords


def _lower_bound(flow: _Flow) -> float:
    return flow.center if flow.section == "v=0" else 0.0
