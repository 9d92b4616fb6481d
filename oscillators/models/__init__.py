"""System factories: smooth oscillators, and in :mod:`.friction` the
non-smooth ones (Coulomb friction, braking zone, quadratic damping, belt friction).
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
