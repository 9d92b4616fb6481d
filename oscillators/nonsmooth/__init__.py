"""Friction oscillators: Coulomb friction, a braking zone, quadratic damping and stick-slip.

Dry friction makes the vector field discontinuous, so these systems are *hybrid*: a set of
modes, each with a smooth law of motion, and events that switch between them. The
friction law is never smoothed (no ``tanh``, no ``sign`` inside a right-hand side): every
slip mode has a constant-sign friction branch and is integrated by ``solve_ivp`` up to its
switching event; sticking is a mode of its own whose motion (rest, or riding along with a
belt at speed ``v0``) is known exactly, and whose end (the friction needed to stick
exceeds the threshold) is computed in closed form. So there is no chattering: a mode
switch happens only where the physics switches.

Contents (textbook Sections 5.2-5.3):

* :func:`coulomb` -- ``x'' + x = -c0 sgn(x')`` (Eqs. (5.15)-(5.16)) and
  :func:`coulomb_turning_points`, the exact sequence from the energy balance (5.19);
* :func:`braking_zone` -- a spring with a braking force acting only in ``|x| <= w``
  (Exercise 5.5), :func:`braking_zone_turning_points` and the counting rule
  :func:`braking_zone_half_vibrations`;
* :func:`turbulent_turning_points` -- quadratic damping, Eq. (5.17), for a linear spring,
  the pendulum of Exercise 5.6, or any potential;
* :func:`stick_slip` (Eqs. (5.25)-(5.26)) and :func:`froude_pendulum` (Example 5.8,
  Exercise 5.7) on a moving belt or shaft, and :func:`stick_slip_cycle`, the limit cycle
  that is reached in finite time.

Examples
--------
>>> s = coulomb(0.5)
>>> tr = s.integrate((3.2, 0.0), 20.0)
>>> [round(float(x), 9) for x in tr.event_states["turning"][:, 0]]
[-2.2, 1.2, -0.2]
>>> tr.modes[-1], round(float(tr.x[-1]), 9)
('stick', -0.2)
"""

# The code lives in one submodule per oscillator: _hybrid (the event-driven engine shared by
# all), coulomb_friction, braking (Exercise 5.5), turbulent (Exercise 5.6), belt and
# belt_cycle (Exercise 5.7). The public names are re-exported here.
from __future__ import annotations

from .belt import BeltEquilibrium, BeltFriction, friction_law, froude_pendulum, stick_slip
from .belt_cycle import StickSlipCycle, stick_slip_cycle
from .braking import (
    BrakingSequence,
    BrakingZone,
    braking_zone,
    braking_zone_half_vibrations,
    braking_zone_turning_points,
)
from .coulomb_friction import Coulomb, CoulombSequence, coulomb, coulomb_turning_points
from .turbulent import TurbulentSequence, turbulent_turning_points

__all__ = [
    "BeltEquilibrium",
    "BeltFriction",
    "BrakingSequence",
    "BrakingZone",
    "Coulomb",
    "CoulombSequence",
    "StickSlipCycle",
    "TurbulentSequence",
    "braking_zone",
    "braking_zone_half_vibrations",
    "braking_zone_turning_points",
    "coulomb",
    "coulomb_turning_points",
    "friction_law",
    "froude_pendulum",
    "stick_slip",
    "stick_slip_cycle",
    "turbulent_turning_points",
]
