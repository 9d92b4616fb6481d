"""The oscillators of the chapter as :class:`~oscillators.core.System` objects.

Every factory returns the textbook's dimensionless form ``x'' = accel(x, v)`` with a
vectorised ``accel``, its analytic Jacobian, the potential or first integral where one
exists, the equation in LaTeX and a stiffness hint for :func:`oscillators.simulate`.
Parameters are validated: a bad value raises ``ValueError`` naming the parameter and its
admissible range.

- :mod:`.conservative`: harmonic, Duffing, quadratic spring, pendulum, rotating hoop,
  a point mass on a curve;
- :mod:`.damped`: linear damping, the damped pendulum;
- :mod:`.self_excited`: van der Pol, Rayleigh, a Lienard system, weakly nonlinear
  ``x'' + x = eps f(x, x')``;
- :mod:`.friction`: Coulomb friction, a braking zone, quadratic damping, stick-slip on a
  belt and Froude's pendulum (hybrid systems that switch modes at events).

Examples
--------
>>> from oscillators import models
>>> s = models.duffing(0.5)
>>> s.name, float(s.accel(1.0, 0.0))
('Duffing', -1.5)
"""

from oscillators.models.conservative import (
    PointOnCurve,
    duffing,
    harmonic,
    pendulum,
    point_on_curve,
    quadratic,
    rotating_hoop,
)
from oscillators.models.damped import damped_pendulum, linear_damped
from oscillators.models.friction import (
    BeltEquilibrium,
    BeltFriction,
    BrakingSequence,
    BrakingZone,
    Coulomb,
    CoulombSequence,
    TurbulentSequence,
    braking_zone,
    braking_zone_half_vibrations,
    braking_zone_turning_points,
    coulomb,
    coulomb_turning_points,
    friction_law,
    froude_pendulum,
    stick_slip,
    turbulent,
    turbulent_turning_points,
)
from oscillators.models.self_excited import (
    WeaklyNonlinear,
    lienard_system,
    rayleigh,
    van_der_pol,
    weakly_nonlinear,
)

__all__ = [
    "BeltEquilibrium",
    "BeltFriction",
    "BrakingSequence",
    "BrakingZone",
    "Coulomb",
    "CoulombSequence",
    "PointOnCurve",
    "TurbulentSequence",
    "WeaklyNonlinear",
    "braking_zone",
    "braking_zone_half_vibrations",
    "braking_zone_turning_points",
    "coulomb",
    "coulomb_turning_points",
    "damped_pendulum",
    "duffing",
    "friction_law",
    "froude_pendulum",
    "harmonic",
    "lienard_system",
    "linear_damped",
    "pendulum",
    "point_on_curve",
    "quadratic",
    "rayleigh",
    "rotating_hoop",
    "stick_slip",
    "turbulent",
    "turbulent_turning_points",
    "van_der_pol",
    "weakly_nonlinear",
]
