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
  the pendulum of Exercise 5.6, or any potential; :func:`turbulent`, the same damping as a
  smooth system;
* :func:`stick_slip` (Eqs. (5.25)-(5.26)) and :func:`froude_pendulum` (Example 5.8,
  Exercise 5.7) on a moving belt or shaft (their limit cycle, reached in finite time, is
  :func:`oscillators.analysis.stick_slip_cycle`).

Examples
--------
>>> from oscillators.models.friction import coulomb
>>> s = coulomb(0.5)
>>> tr = s.integrate((3.2, 0.0), 20.0)
>>> [round(float(x), 9) for x in tr.event_states["turning"][:, 0]]
[-2.2, 1.2, -0.2]
>>> tr.modes[-1], round(float(tr.x[-1]), 9)
('stick', -0.2)
"""

# One submodule per oscillator (coulomb, braking_zone, quadratic_damping, belt with its
# friction law in belt_friction_law), and the event-driven engine they share: hybrid (the
# modes and their switches) and hybrid_run (what a run records). The public names are
# re-exported here.
from __future__ import annotations

from oscillators.models.friction.belt import (
    BeltEquilibrium,
    BeltFriction,
    froude_pendulum,
    stick_slip,
)
from oscillators.models.friction.belt_friction_law import friction_law
from oscillators.models.friction.braking_zone import (
    BrakingSequence,
    BrakingZone,
    braking_zone,
    braking_zone_half_vibrations,
    braking_zone_turning_points,
)
from oscillators.models.friction.coulomb import (
    Coulomb,
    CoulombSequence,
    coulomb,
    coulomb_turning_points,
)
from oscillators.models.friction.quadratic_damping import (
    TurbulentSequence,
    turbulent,
    turbulent_turning_points,
)

__all__ = [
    "BeltEquilibrium",
    "BeltFriction",
    "BrakingSequence",
    "BrakingZone",
    "Coulomb",
    "CoulombSequence",
    "TurbulentSequence",
    "braking_zone",
    "braking_zone_half_vibrations",
    "braking_zone_turning_points",
    "coulomb",
    "coulomb_turning_points",
    "friction_law",
    "froude_pendulum",
    "stick_slip",
    "turbulent",
    "turbulent_turning_points",
]

