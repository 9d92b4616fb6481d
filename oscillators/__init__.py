"""oscillators: the tested science behind the executable companion to the textbook chapter
"Autonomous Single Oscillator" (conservative, dissipative and self-excited oscillators with one
degree of freedom).

A system is data (:mod:`oscillators.models`); analyses are functions applied to it. The
layers, each depending only on the ones before it:

- :mod:`oscillators.core`: System, Trajectory, Event, simulate, the formula grammar;
- :mod:`oscillators.models`: the system factories, friction in :mod:`oscillators.models.friction`;
- :mod:`oscillators.analysis`: energy and period, exact solutions, fixed points,
  bifurcations, manifolds, limit cycles, Lienard's theorem, energy balance;
- :mod:`oscillators.asymptotics`: Lindstedt-Poincare, variational route, averaging,
  relaxation;
- :mod:`oscillators.figures`: every figure, ``draw_*(...) -> Figure``;
- :mod:`oscillators.teaching`: the explorers (``osc.explorers``) and the answer checkers
  (``osc.check``).

This namespace holds the names a chapter uses most; everything else is reached through the
layer it belongs to, e.g. ``osc.figures.draw_phase_portrait``.

Examples
--------
>>> import oscillators as osc
>>> round(osc.period(osc.duffing(0.0), amplitude=1.0), 12) == round(2 * 3.141592653589793, 12)
True
"""

from oscillators import analysis, asymptotics, core, figures, models, teaching
from oscillators.analysis import (
    NoCycleError,
    critical_points,
    duffing_exact,
    energy_form,
    energy_per_turn,
    fixed_points,
    lienard_conditions,
    limit_cycle,
    limit_cycles,
    linear_damped_exact,
    linearise,
    pendulum_exact,
    period,
    phase_curve,
    return_map,
    separatrices,
    separatrix_energy,
    stick_slip_cycle,
    trapping_region,
    turning_points,
)
from oscillators.asymptotics import (
    averaging,
    lindstedt,
    relaxation,
    relaxation_system,
    variational,
)
from oscillators.core import (
    Event,
    System,
    Trajectory,
    section,
    simulate,
)
from oscillators.models import (
    braking_zone,
    braking_zone_turning_points,
    coulomb,
    coulomb_turning_points,
    damped_pendulum,
    duffing,
    froude_pendulum,
    harmonic,
    lienard_system,
    linear_damped,
    pendulum,
    point_on_curve,
    quadratic,
    rayleigh,
    rotating_hoop,
    stick_slip,
    turbulent,
    turbulent_turning_points,
    van_der_pol,
    weakly_nonlinear,
)
from oscillators.teaching import check, explorers

__version__ = "0.1.0"

__all__ = [
    "Event",
    "NoCycleError",
    "System",
    "Trajectory",
    "analysis",
    "asymptotics",
    "averaging",
    "braking_zone",
    "braking_zone_turning_points",
    "check",
    "core",
    "coulomb",
    "coulomb_turning_points",
    "critical_points",
    "damped_pendulum",
    "duffing",
    "duffing_exact",
    "energy_form",
    "energy_per_turn",
    "explorers",
    "figures",
    "fixed_points",
    "froude_pendulum",
    "harmonic",
    "lienard_conditions",
    "lienard_system",
    "limit_cycle",
    "limit_cycles",
    "lindstedt",
    "linear_damped",
    "linear_damped_exact",
    "linearise",
    "models",
    "pendulum",
    "pendulum_exact",
    "period",
    "phase_curve",
    "point_on_curve",
    "quadratic",
    "rayleigh",
    "relaxation",
    "relaxation_system",
    "return_map",
    "rotating_hoop",
    "section",
    "separatrices",
    "separatrix_energy",
    "simulate",
    "stick_slip",
    "stick_slip_cycle",
    "teaching",
    "trapping_region",
    "turbulent",
    "turbulent_turning_points",
    "turning_points",
    "van_der_pol",
    "variational",
    "weakly_nonlinear",
]
