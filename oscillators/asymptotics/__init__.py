"""Perturbation methods and how accurate their truncations are.

- :mod:`.lindstedt` and :mod:`.variational`: the periodic solution of
  ``x'' + x + eps g(x) = 0`` as a series, by Lindstedt-Poincare and by the action;
- :mod:`.exact_series`, :mod:`.euler_lagrange`: the series of the exact Duffing solution,
  the equation of motion from a Lagrange function;
- :mod:`.averaging` (with the means, the amplitude law and the cycles of the averaged
  equations in their own modules): ``x'' + x = eps f(x, x')`` for small ``eps``;
- :mod:`.two_timing`: the reduced functional (5.30) of the two-timing step behind it;
- :mod:`.relaxation`, :mod:`.waveform`: the slow-fast limit for large ``mu``;
- :mod:`.accuracy`, :mod:`.cycle_family`, :mod:`.envelope`: the truncations against
  exact or numerical solutions.

Examples
--------
>>> from oscillators import asymptotics
>>> asymptotics.lindstedt("x**3", 1).omega
3*a**2*epsilon/8 + 1
>>> round(asymptotics.averaging("(1 - x**2)*v").cycles[0].amplitude, 9)
2.0
"""

from oscillators.asymptotics.accuracy import ErrorGrowth, duffing_error_growth
from oscillators.asymptotics.averaged_cycles import CycleAmplitude
from oscillators.asymptotics.averaging import AveragingResult, averaging
from oscillators.asymptotics.cycle_family import (
    SMALL_MU_MAX,
    CycleFamily,
    cycle_family,
    vdp_period_series,
)
from oscillators.asymptotics.envelope import EnvelopeComparison, envelope_comparison
from oscillators.asymptotics.euler_lagrange import euler_lagrange
from oscillators.asymptotics.exact_series import (
    CnAnsatz,
    cos_power,
    duffing_cn_ansatz,
    duffing_exact_period_series,
    elliptic_k_series,
)
from oscillators.asymptotics.lindstedt import LindstedtResult, LindstedtSymbols, lindstedt
from oscillators.asymptotics.relaxation import (
    AIRY_ALPHA,
    AsymptoticRangeWarning,
    RelaxationResult,
    SlowBranch,
    relaxation,
    relaxation_system,
)
from oscillators.asymptotics.two_timing import TwoTimingFunctional, two_timing_functional
from oscillators.asymptotics.variational import (
    VariationalResult,
    VariationalStep,
    action_integrand,
    variational,
)
from oscillators.asymptotics.waveform import RelaxationWaveform, relaxation_waveform

__all__ = [
    "AIRY_ALPHA",
    "SMALL_MU_MAX",
    "AsymptoticRangeWarning",
    "AveragingResult",
    "CnAnsatz",
    "CycleAmplitude",
    "CycleFamily",
    "EnvelopeComparison",
    "ErrorGrowth",
    "LindstedtResult",
    "LindstedtSymbols",
    "RelaxationResult",
    "RelaxationWaveform",
    "SlowBranch",
    "TwoTimingFunctional",
    "VariationalResult",
    "VariationalStep",
    "action_integrand",
    "averaging",
    "cos_power",
    "cycle_family",
    "duffing_cn_ansatz",
    "duffing_error_growth",
    "duffing_exact_period_series",
    "elliptic_k_series",
    "envelope_comparison",
    "euler_lagrange",
    "lindstedt",
    "relaxation",
    "relaxation_system",
    "relaxation_waveform",
    "two_timing_functional",
    "variational",
    "vdp_period_series",
]
