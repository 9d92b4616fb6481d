"""The oscillator plus the divergence integral, in phase or in Liénard coordinates."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.polynomial import Polynomial

from oscillators.core.system import System

__all__ = ["LienardCoordinates", "PhaseCoordinates"]

Array = np.ndarray


def _horner(coef: tuple[float, ...]) -> Callable[[float], float]:
    """Fast scalar evaluation of a polynomial with the given (ascending) coefficients."""
    rev = coef[::-1]

    def p(x: float) -> float:
        out = 0.0
        for c in rev:
            out = out * x + c
        return out

    return p


class PhaseCoordinates:
    """The oscillator plus the divergence integral ``q`` in the phase plane ``(x, v)``.

    The state is ``z = (x, v, q)`` with ``q' = div f = d accel / dv``; ``rhs`` and ``jac``
    are what the integrators call (the analytic ``system.jac`` when there is one, else
    central differences). :class:`LienardCoordinates` has the same interface.

    Examples
    --------
    >>> import numpy as np, oscillators as osc
    >>> pc = PhaseCoordinates(osc.van_der_pol(1.0))
    >>> z = pc.to_z(0.0, 0.5)
    >>> [float(r) for r in pc.rhs(0.0, z)]         # x' = v, v' = accel, q' = -mu (x^2 - 1)
    [0.5, 0.5, 1.0]
    """

    name = "phase"

    def __init__(self, system: System) -> None:
        accel, sjac = system.accel, system.jac
        if sjac is not None:

            def dfdv(x: float, v: float) -> float:
                return float(sjac(x, v)[1])

            def jac(t: float, z: Array) -> list[list[float]]:
                ax, av = sjac(z[0], z[1])
                return [[0.0, 1.0, 0.0], [float(ax), float(av), 0.0], [0.0, 0.0, 0.0]]

        else:

            def dfdv(x: float, v: float) -> float:
                h = 1e-6 * (1.0 + abs(v))
                return (float(accel(x, v + h)) - float(accel(x, v - h))) / (2 * h)

            def jac(t: float, z: Array) -> list[list[float]]:
                x, v = z[0], z[1]
                h = 1e-7 * (1.0 + abs(x))
                ax = (float(accel(x + h, v)) - float(accel(x - h, v))) / (2 * h)
                return [[0.0, 1.0, 0.0], [ax, dfdv(x, v), 0.0], [0.0, 0.0, 0.0]]

        def rhs(t: float, z: Array) -> list[float]:
            x, v = z[0], z[1]
            return [v, float(accel(x, v)), dfdv(x, v)]

        self.rhs, self.jac = rhs, jac

    def to_z(self, x: float, v: float) -> Array:
        """The state ``z`` at ``(x, v)`` with the divergence integral ``q = 0``."""
        return np.array([x, v, 0.0])

    def v_of(self, z: Array) -> Array:
        """The velocity ``v`` of state(s) ``z`` (shape (3,) or (3, n))."""
        return z[1]

    def scalar_v(self) -> Callable[[Array], float]:
        """A fast ``v(z)`` for one state (used by the event functions)."""
        return lambda z: z.item(1)


class LienardCoordinates(PhaseCoordinates):
    """Liénard coordinates ``(x, w = v + F(x))``: ``x' = w - F(x)``, ``w' = -g(x)``.

    For ``accel = -f(x) v - g(x)`` with ``F' = f``, ``F(0) = 0`` (see
    :func:`~oscillators.analysis.cycles.structure.lienard_form`). The state is
    ``z = (x, w, q)``; ``q' = div f = -f(x)`` as in phase coordinates, since the change of
    coordinates has determinant 1. The fast jumps of a relaxation oscillation are
    horizontal here, which is why stiff systems are integrated in these coordinates.

    Examples
    --------
    >>> import oscillators as osc
    >>> from oscillators.analysis.cycles.structure import lienard_form
    >>> s = osc.van_der_pol(1.0)
    >>> lc = LienardCoordinates(s, *lienard_form(s))
    >>> z = lc.to_z(2.0, 0.0)                          # w = F(2) = 8/3 - 2
    >>> round(float(z[1]), 12), round(float(lc.v_of(z)), 12)
    (0.666666666667, 0.0)
    """

    name = "lienard"

    def __init__(self, system: System, f: Polynomial, g: Polynomial | None) -> None:
        F = f.integ()
        self.F = F - F(0.0)
        fF, ff, fdf = (_horner(tuple(map(float, p.coef))) for p in (self.F, f, f.deriv()))
        if g is not None:
            fg, fdg = (_horner(tuple(map(float, p.coef))) for p in (g, g.deriv()))
        else:
            acc = system.accel

            def fg(x: float) -> float:
                return -float(acc(x, 0.0))

            def fdg(x: float) -> float:
                if system.jac is not None:
                    return -float(system.jac(x, 0.0)[0])
                h = 1e-7 * (1.0 + abs(x))
                return -(float(acc(x + h, 0.0)) - float(acc(x - h, 0.0))) / (2 * h)

        # states arrive as numpy arrays: z.tolist() gives Python floats, whose arithmetic
        # is several times faster than numpy scalars' (this is the inner loop)
        def rhs(t: float, z: Array) -> list[float]:
            x, w, _ = z.tolist()
            return [w - fF(x), -fg(x), -ff(x)]

        def jac(t: float, z: Array) -> list[list[float]]:
            x = z.item(0)
            return [[-ff(x), 1.0, 0.0], [-fdg(x), 0.0, 0.0], [-fdf(x), 0.0, 0.0]]

        self.rhs, self.jac, self.fF, self.ff, self.fg = rhs, jac, fF, ff, fg

    def to_z(self, x: float, v: float) -> Array:
        return np.array([x, v + self.fF(x), 0.0])

    def v_of(self, z: Array) -> Array:
        x = z[0]
        if np.ndim(x):
            return z[1] - self.F(np.asarray(x, dtype=float))
        return z[1] - self.fF(float(x))

    def scalar_v(self) -> Callable[[Array], float]:
        fF = self.fF

        def v(z: Array) -> float:
            x, w, _ = z.tolist()
            return w - fF(x)

        return v

    def resolves(self, x: float, rtol: float) -> bool:
        """Whether ``v = w - F(x)`` keeps its accuracy near ``x``.

        The solver controls ``w`` to ``rtol |F(x)|``; on a slow branch ``v`` is only about
        ``g(x)/f(x)``. Far out (a start far from the cycle) phase coordinates are safer.
        """
        slow = abs(self.fg(x)) / max(abs(self.ff(x)), 1e-300)
        return rtol * abs(self.fF(x)) <= 1e-2 * max(slow, 1e-300)
