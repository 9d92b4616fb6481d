"""Perturbation methods: Lindstedt-Poincare, the variational route,
averaging, relaxation oscillations, and how accurate their truncations are.
"""

from oscillators.asymptotics.accuracy import ErrorGrowth, duffing_error_growth
from oscillators.asymptotics.averaging import AveragingResult, CycleAmplitude, CycleList, averaging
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
    "CycleList",
    "EnvelopeComparison",
    "ErrorGrowth",
    "LindstedtResult",
    "LindstedtSymbols",
    "RelaxationResult",
    "RelaxationWaveform",
    "SlowBranch",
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
    "variational",
    "vdp_period_series",
]
