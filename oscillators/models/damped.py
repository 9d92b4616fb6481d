"""Linearly damped oscillators as systems: the damped spring and the damped pendulum.

What every factory returns is described in :mod:`oscillators.models`.

Examples
--------
>>> s = damped_pendulum(0.2)
>>> round(float(s.accel(0.0, 1.0)), 12)
-0.4
"""

from __future__ import annotations

import numpy as np

from oscillators.core import validate as val
from oscillators.core.system import System
from oscillators.models._terms import damping_stiffness, signed_term, zeros_of

__all__ = ["damped_pendulum", "linear_damped"]

# -- dissipative oscillators -----------------------------------------------------------
def linear_damped(delta: float) -> System:
    """The linear damped oscillator ``x'' + 2 delta x' + x = 0``.

    Parameters
    ----------
    delta : float
        Damping ratio, any finite real (``delta < 0`` gives negative damping).

    Examples
    --------
    >>> float(linear_damped(0.1).accel(0.0, 1.0))
    -0.2
    """
    delta = val.finite("delta", delta)
    return System(
        "linear damped",
        lambda x, v: -np.asarray(x, float) - 2 * delta * np.asarray(v, float) + zeros_of(x, v),
        params={"delta": delta},
        jac=lambda x, v: (-1.0 + zeros_of(x, v), -2 * delta + zeros_of(x, v)),
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2,
        conservative=delta == 0,
        stiffness=damping_stiffness(delta),
        equation=r"\ddot x" + signed_term(2 * delta, r"\dot x") + " + x = 0",
    )


def damped_pendulum(delta: float) -> System:
    """The viscously damped pendulum ``phi'' + 2 delta phi' + sin(phi) = 0`` (Eq. (5.14)).

    Parameters
    ----------
    delta : float
        Lehr's damping ratio, >= 0.

    Examples
    --------
    >>> s = damped_pendulum(0.25)
    >>> float(s.accel(0.0, 1.0)), s.conservative
    (-0.5, False)
    """
    delta = val.nonnegative("delta", delta)
    return System(
        "damped pendulum",
        lambda x, v: -np.sin(x) - 2 * delta * np.asarray(v, float) + zeros_of(x, v),
        params={"delta": delta},
        jac=lambda x, v: (-np.cos(x) + zeros_of(x, v), -2 * delta + zeros_of(x, v)),
        potential=lambda x: 2.0 * np.sin(0.5 * np.asarray(x, float)) ** 2,
        conservative=delta == 0,
        stiffness=damping_stiffness(delta),
        equation=rf"\ddot\varphi + {2 * delta:g}\,\dot\varphi + \sin\varphi = 0",
        coordinate=r"\varphi",
        angle=True,
    )
