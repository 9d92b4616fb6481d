"""Conservative oscillators as systems: Duffing, pendulum, quadratic spring, hoop, curve.

What every factory returns is described in :mod:`oscillators.models`.

Examples
--------
>>> s = duffing(0.5)
>>> float(s.accel(1.0, 0.0))
-1.5
>>> [float(d) for d in s.jac(1.0, 0.0)]
[-2.5, 0.0]
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from oscillators.core import validate as val
from oscillators.core.symbols import X
from oscillators.core.system import System
from oscillators.models._terms import as_sympy, lambdify_in, zeros_of
from oscillators.models.symbolic import SmoothModel

__all__ = [
    "PointOnCurve",
    "duffing",
    "harmonic",
    "pendulum",
    "point_on_curve",
    "quadratic",
    "rotating_hoop",
]

Array = np.ndarray

_EPS, _OMEGA0, _OMEGA = sp.symbols("eps omega0 omega", real=True)
#: The one definition of each law of motion (accel, Jacobian, LaTeX and browser code).
HARMONIC = SmoothModel(-X, ())
DUFFING = SmoothModel(-X - _EPS * X**3, (_EPS,))
QUADRATIC = SmoothModel(-X - _EPS * X**2, (_EPS,))
PENDULUM = SmoothModel(-_OMEGA0**2 * sp.sin(X), (_OMEGA0,), coordinate=r"\varphi")
ROTATING_HOOP = SmoothModel(sp.sin(X) * (_OMEGA**2 * sp.cos(X) - 1), (_OMEGA,),
                            coordinate=r"\theta")


# -- conservative oscillators -------------------------------------------------------------
def harmonic() -> System:
    """The linear oscillator ``x'' + x = 0`` (a reference for tests).

    Examples
    --------
    >>> float(harmonic().energy(1.0, 0.0))
    0.5
    """
    return HARMONIC.system(
        "harmonic", {}, potential=lambda x: 0.5 * np.asarray(x, dtype=float) ** 2,
        conservative=True,
    )


def duffing(eps: float) -> System:
    """Duffing's oscillator ``x'' + x + eps x^3 = 0`` (textbook Eq. (5.1)).

    Parameters
    ----------
    eps : float
        Any finite real number: ``eps > 0`` hardening, ``eps < 0`` softening spring.

    Examples
    --------
    >>> s = duffing(-1 / 6)
    >>> round(float(s.potential(1.0)), 6)
    0.458333
    """
    eps = val.finite("eps", eps)
    return DUFFING.system(
        "Duffing", {"eps": eps},
        potential=lambda x: 0.5 * np.square(x) + 0.25 * eps * np.asarray(x, float) ** 4,
        conservative=True,
    )


def quadratic(eps: float) -> System:
    """The asymmetric spring ``x'' + x + eps x^2 = 0`` (textbook Exercise 5.3).

    Parameters
    ----------
    eps : float
        Any finite real number.

    Examples
    --------
    >>> round(float(quadratic(0.1).energy(1.0, 0.0)), 4)
    0.5333
    """
    eps = val.finite("eps", eps)
    return QUADRATIC.system(
        "quadratic spring", {"eps": eps},
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2 + eps * np.asarray(x, float) ** 3 / 3,
        conservative=True,
    )


def pendulum(omega0: float = 1.0) -> System:
    """The mathematical pendulum ``phi'' + omega0^2 sin(phi) = 0`` (textbook Example 5.2).

    Parameters
    ----------
    omega0 : float
        The small-amplitude angular frequency, > 0.

    Examples
    --------
    >>> s = pendulum()
    >>> s.angle, float(s.potential(np.pi))
    (True, 2.0)
    """
    w2 = val.rate("omega0", omega0) ** 2
    return PENDULUM.system(
        "pendulum", {"omega0": math.sqrt(w2)},
        potential=lambda x: 2.0 * w2 * np.sin(0.5 * np.asarray(x, float)) ** 2,
        conservative=True,
        angle=True,
    )


def rotating_hoop(omega: float) -> System:
    """A bead on a hoop spinning about its vertical diameter (textbook Exercise 5.1).

    ``theta'' - omega^2 sin(theta) cos(theta) + sin(theta) = 0`` with the modified
    potential ``-cos(theta) + (omega^2/4) cos(2 theta)``.

    Parameters
    ----------
    omega : float
        Spin rate over the pendulum frequency, >= 0 (two off-axis minima for omega > 1).

    Examples
    --------
    >>> s = rotating_hoop(2.0)
    >>> round(float(s.accel(np.arccos(0.25), 0.0)), 12)
    0.0
    """
    w2 = val.in_range("omega", omega, 0.0, val.MAX_RATE) ** 2
    return ROTATING_HOOP.system(
        "rotating hoop", {"omega": math.sqrt(w2)},
        potential=lambda x: -np.cos(x) + 0.25 * w2 * np.cos(2 * np.asarray(x, float)),
        conservative=True,
        angle=True,
    )


@dataclass(frozen=True, eq=False, repr=False)
class PointOnCurve(System):
    """A point mass on a frictionless curve ``y(x)`` (see :func:`point_on_curve`).

    Attributes
    ----------
    height, slope : callable
        ``y(x)`` and ``y'(x)``, vectorised.
    mass : callable
        The effective inertia ``1 + y'(x)^2``.
    y_expr : sympy expression or None
        The curve as given, or None when ``y`` was a callable.

    Examples
    --------
    >>> import sympy as sp
    >>> s = point_on_curve(sp.Symbol("x") ** 2 / 2)
    >>> s.y_expr, float(s.height(2.0)), float(s.slope(2.0)), float(s.mass(2.0))
    (x**2/2, 2.0, 2.0, 5.0)
    """

    height: Callable[[Array], Array] | None = None
    slope: Callable[[Array], Array] | None = None
    mass: Callable[[Array], Array] | None = None
    y_expr: Any = None


def point_on_curve(
    y: Any,
    g: float = 1.0,
    *,
    dy: Callable | None = None,
    d2y: Callable | None = None,
) -> PointOnCurve:
    """A point mass sliding on a frictionless curve ``y(x)`` under gravity.

    From the Lagrangian of textbook Example 5.3 (kinetic energy ``(1 + y'^2) v^2 / 2``,
    potential ``g y``): ``x'' = -(y' y'' v^2 + g y') / (1 + y'^2)``. The first integral is
    the energy ``(1 + y'^2) v^2 / 2 + g y(x)``; ``potential`` is ``g y(x)``.

    Parameters
    ----------
    y : sympy expression in ``x``, or callable
        The curve. For a callable, also pass its derivatives ``dy`` and ``d2y``.
    g : float
        Gravity in the chosen units, > 0.
    dy, d2y : callable, optional
        ``y'`` and ``y''`` when ``y`` is a callable (no analytic Jacobian then).

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> s = point_on_curve(x**2 / 2)          # a parabolic bowl
    >>> float(s.accel(1.0, 0.0)), float(s.energy(1.0, 1.0))
    (-0.5, 1.5)
    """
    g = val.positive("g", g)
    if isinstance(y, (sp.Basic, int, float)):
        expr = as_sympy(y, "y", ("x",))
        xs = next((s for s in expr.free_symbols if s.name == "x"), sp.Symbol("x"))
        vs = sp.Symbol("v")
        y1, y2 = sp.diff(expr, xs), sp.diff(expr, xs, 2)
        acc = -(y1 * y2 * vs**2 + g * y1) / (1 + y1**2)
        h, h1 = lambdify_in(expr, ("x",)), lambdify_in(y1, ("x",))
        h2 = lambdify_in(y2, ("x",))
        # the derivatives as sympy writes them: simplifying them took 0.3-0.9 s per curve,
        # for the same values (their denominators are powers of 1 + y'^2 > 0)
        dfx, dfv = (lambdify_in(sp.diff(acc, s), ("x", "v")) for s in (xs, vs))
        jac = lambda x, v: (dfx(x, v), dfv(x, v))  # noqa: E731
        eq = rf"(1 + y'^2)\ddot x + y'y''\dot x^2 + {g:g}\,y' = 0,\quad y = {sp.latex(expr)}"
    elif callable(y):
        if not (callable(dy) and callable(d2y)):
            raise ValueError("dy and d2y (callables y'(x), y''(x)) are required when y is callable")
        for name, fn in (("y", y), ("dy", dy), ("d2y", d2y)):
            val.probe(name, fn, 0.0)
        expr, h, h1, h2, jac = None, y, dy, d2y, None
        eq = r"(1 + y'^2)\ddot x + y'y''\dot x^2 + g\,y' = 0"
    else:
        raise ValueError(f"y must be a sympy expression in x or a callable, got {y!r}")

    def accel(x: Array, v: Array) -> Array:
        s1, s2 = np.asarray(h1(x), float), np.asarray(h2(x), float)
        speed2 = np.asarray(v, float) ** 2
        return -(s1 * s2 * speed2 + g * s1) / (1.0 + s1**2) + zeros_of(x, v)

    def mass(x: Array) -> Array:
        return 1.0 + np.asarray(h1(x), float) ** 2

    return PointOnCurve(
        "point on curve",
        accel,
        params={"g": g},
        jac=jac,
        potential=lambda x: g * np.asarray(h(x), float),
        first_integral=lambda x, v: (
            0.5 * mass(x) * np.asarray(v, float) ** 2 + g * np.asarray(h(x), float)
        ),
        conservative=True,
        equation=eq,
        height=h,
        slope=h1,
        mass=mass,
        y_expr=expr,
    )
