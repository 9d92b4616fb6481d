"""Analyses applied to systems: functions that take a System and return a result.

- :mod:`.energy`, :mod:`.wells`, :mod:`.period`: turning points, phase curves, critical
  energies, the period by quadrature;
- :mod:`.exact`: the closed-form solutions (Duffing, pendulum, linear damping);
- :mod:`.fixed_points`, :mod:`.bifurcation`, :mod:`.manifolds`: equilibria, their type,
  their branches over a parameter, the separatrices of saddles;
- :mod:`.cycles`: limit cycles with their Floquet multipliers; :mod:`.lienard`: the
  hypotheses of Lienard's theorem;
- :mod:`.energy_balance`, :mod:`.sticking`, :mod:`.belt_cycle`: energy per turn and
  trapping regions, stick phases, the stick-slip cycle; :mod:`.regularised_friction`: the
  belt oscillator with its friction jump smoothed, to cross-check sticking;
  :mod:`.signal`: a frequency measured off a simulated signal.

Examples
--------
>>> import oscillators as osc
>>> from oscillators import analysis
>>> round(analysis.period(osc.harmonic(), amplitude=1.0), 9)
6.283185307
>>> round(analysis.limit_cycle(osc.van_der_pol(1.0)).amplitude, 4)
2.0086
"""

from oscillators.analysis.belt_cycle import StickSlipCycle, stick_slip_cycle
from oscillators.analysis.bifurcation import (
    Branch,
    EquilibriumScan,
    LocalBifurcation,
    classify_bifurcation,
    critical_parameter,
    scan_equilibria,
)
from oscillators.analysis.cycles import (
    CycleScan,
    LimitCycle,
    NoCycleError,
    ReturnMap,
    limit_cycle,
    limit_cycles,
    return_map,
)
from oscillators.analysis.energy import (
    CriticalPoint,
    PhaseCurve,
    critical_points,
    energy_form,
    phase_curve,
    separatrix_energy,
    turning_points,
)
from oscillators.analysis.energy_balance import (
    TrappingRegion,
    TurnEnergy,
    energy_per_turn,
    trapping_region,
)
from oscillators.analysis.exact import (
    DuffingSolution,
    LinearDampedSolution,
    PendulumSolution,
    cn_sn_dn,
    duffing_exact,
    linear_damped_exact,
    pendulum_exact,
    pendulum_period,
)
from oscillators.analysis.fixed_points import (
    FixedPoint,
    classify,
    fixed_points,
    jacobian_at,
    linearise,
)
from oscillators.analysis.lienard import (
    Hypothesis,
    LienardConditions,
    lienard_conditions,
    parse_expression,
)
from oscillators.analysis.manifolds import Separatrices, separatrices
from oscillators.analysis.period import period
from oscillators.analysis.regularised_friction import RegularisedRun, regularised_run
from oscillators.analysis.signal import measured_frequency
from oscillators.analysis.sticking import stick_intervals, sticky_set
from oscillators.analysis.swing_circles import SwingCircles, swing_circles

__all__ = [
    "Branch",
    "CriticalPoint",
    "CycleScan",
    "DuffingSolution",
    "EquilibriumScan",
    "FixedPoint",
    "Hypothesis",
    "LienardConditions",
    "LimitCycle",
    "LinearDampedSolution",
    "LocalBifurcation",
    "NoCycleError",
    "PendulumSolution",
    "PhaseCurve",
    "RegularisedRun",
    "ReturnMap",
    "Separatrices",
    "StickSlipCycle",
    "SwingCircles",
    "TrappingRegion",
    "TurnEnergy",
    "classify",
    "classify_bifurcation",
    "cn_sn_dn",
    "critical_parameter",
    "critical_points",
    "duffing_exact",
    "energy_form",
    "energy_per_turn",
    "fixed_points",
    "jacobian_at",
    "lienard_conditions",
    "limit_cycle",
    "limit_cycles",
    "linear_damped_exact",
    "linearise",
    "measured_frequency",
    "parse_expression",
    "pendulum_exact",
    "pendulum_period",
    "period",
    "phase_curve",
    "regularised_run",
    "return_map",
    "scan_equilibria",
    "separatrices",
    "separatrix_energy",
    "stick_intervals",
    "stick_slip_cycle",
    "sticky_set",
    "swing_circles",
    "trapping_region",
    "turning_points",
]
