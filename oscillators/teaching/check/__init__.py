"""Answer checkers for the exercises of the chapter (textbook Exercises 5.1–5.12).

Each checker takes a student's ``answer`` and the parameters of the exercise (defaults: the
textbook's values), computes the reference with the package, and returns a
:class:`CheckResult` with named fields ``correct``, ``message`` and ``hint`` (and
``status``: ``"correct"``, ``"wrong"``, ``"no answer"`` or ``"unreadable"``). Nothing is
stored: an instructor may pass other parameters, e.g.
``exercise_5_3_period(answer, eps=0.2, x0=0.8)``, and the reference follows.

Answers may be numbers, Python sequences of numbers, strings (formulas such as
``"-5*eps**2*a**2/12"`` or numeric expressions such as ``"3*pi/4"``), SymPy expressions,
or, where the answer is a function, callables. Typed text is read with a whitelist: its
Python syntax tree may contain only number literals, the names the question allows,
``+ - * / **`` (or ``^``) with moderate numeric exponents, and calls of a few mathematical
functions. The SymPy expression is then built node by node from that tree; no text is ever
passed to ``eval``, ``exec`` or ``sympify``. Anything else (attribute access, lambdas,
``__import__``, huge powers such as ``9**9**9``, text longer than 500 characters) gives
the status ``"unreadable"`` with a "could not read your answer" message; a checker never
raises because of an answer (bad *parameters* raise ``ValueError``).

Tolerances: numerical answers are compared with a relative tolerance stated in each
checker's docstring (keyword ``rtol``). Formulas are compared exactly: the difference of
the answer and the reference must vanish identically, which is decided by evaluating both
with 30-digit arithmetic at six pseudo-random points of the variables and requiring
agreement to 1e-15 (exact rational coefficients, so ``0.375`` equals ``3/8`` but ``0.37``
does not). A wrong answer gets a hint that never contains the reference.

:data:`QUESTIONS` lists, per exercise (``"5.1"`` … ``"5.12"``), the questions of the
student edition: a prompt, the checker and its parameters (see :mod:`bookkit.student`).
:data:`VARIANTS` holds what a checker with numeric parameters declares next to its
definition: the :class:`Range` of each parameter within which the exercise keeps its
regime, and its reference answer (per-student variants, see ``bookkit.grading``).

Examples
--------
>>> r = exercise_5_3_period(6.312)                # textbook Exercise 5.3, eps = 0.1, x0 = 1
>>> r.correct, r.status
(True, 'correct')
>>> r = exercise_5_3_period("__import__('os').system('ls')")
>>> r.status, r.message.startswith("Could not read your answer")
('unreadable', True)
>>> exercise_5_3_omega2("-5*eps**2*a**2/12").correct
True
>>> exercise_5_3_period(None).status
'no answer'
"""

from __future__ import annotations

from oscillators.teaching.check._answers import read_formula
from oscillators.teaching.check._judge import Trap as Trap
from oscillators.teaching.check._judge_kind import KIND_VOCABULARY as KIND_VOCABULARY
from oscillators.teaching.check._result import CheckResult
from oscillators.teaching.check._variants import VARIANTS, Range
from oscillators.teaching.check.averaging import (
    exercise_5_8_a_eta,
    exercise_5_8_cycle_amplitudes,
    exercise_5_8_unstable_amplitude,
    exercise_5_9_a_eta,
    exercise_5_9_amplitude,
    exercise_5_10_a_eta,
    exercise_5_10_amplitude,
    exercise_5_10_period,
    exercise_5_11_a_eta,
    exercise_5_11_amplitude,
)
from oscillators.teaching.check.braking import (
    exercise_5_5_energies,
    exercise_5_5_half_vibrations,
    exercise_5_5_sticky_half_width,
    exercise_5_5_turning_points,
)
from oscillators.teaching.check.froude import (
    exercise_5_7_detachment_threshold,
    exercise_5_7_fixed_point_angle,
    exercise_5_7_fixed_point_type,
)
from oscillators.teaching.check.hoop import (
    exercise_5_1_bifurcation_omega,
    exercise_5_1_equilibrium_angle,
    exercise_5_1_equilibrium_type,
    exercise_5_1_potential,
)
from oscillators.teaching.check.pendulum import (
    exercise_5_4_critical_delta,
    exercise_5_4_fixed_point_type,
    exercise_5_4_saddle_eigenvalues,
)
from oscillators.teaching.check.registry import CHECKERS, QUESTIONS, Question
from oscillators.teaching.check.relaxation import (
    exercise_5_12_amplitude,
    exercise_5_12_folds,
    exercise_5_12_landings,
    exercise_5_12_numerical_period,
    exercise_5_12_period_coefficient,
)
from oscillators.teaching.check.series import (
    exercise_5_2_omega,
    exercise_5_2_omega2,
    exercise_5_2_period,
    exercise_5_3_energy,
    exercise_5_3_omega1,
    exercise_5_3_omega2,
    exercise_5_3_period,
    exercise_5_3_series_period,
    exercise_5_3_turning_point,
    exercise_5_3_x1,
)
from oscillators.teaching.check.turbulent import (
    exercise_5_6_first_turning_angle,
    exercise_5_6_turning_angles,
)

__all__ = [
    "CHECKERS",
    "QUESTIONS",
    "VARIANTS",
    "CheckResult",
    "Question",
    "Range",
    "exercise_5_1_bifurcation_omega",
    "exercise_5_1_equilibrium_angle",
    "exercise_5_1_equilibrium_type",
    "exercise_5_1_potential",
    "exercise_5_2_omega",
    "exercise_5_2_omega2",
    "exercise_5_2_period",
    "exercise_5_3_energy",
    "exercise_5_3_omega1",
    "exercise_5_3_omega2",
    "exercise_5_3_period",
    "exercise_5_3_series_period",
    "exercise_5_3_turning_point",
    "exercise_5_3_x1",
    "exercise_5_4_critical_delta",
    "exercise_5_4_fixed_point_type",
    "exercise_5_4_saddle_eigenvalues",
    "exercise_5_5_energies",
    "exercise_5_5_half_vibrations",
    "exercise_5_5_sticky_half_width",
    "exercise_5_5_turning_points",
    "exercise_5_6_first_turning_angle",
    "exercise_5_6_turning_angles",
    "exercise_5_7_detachment_threshold",
    "exercise_5_7_fixed_point_angle",
    "exercise_5_7_fixed_point_type",
    "exercise_5_8_a_eta",
    "exercise_5_8_cycle_amplitudes",
    "exercise_5_8_unstable_amplitude",
    "exercise_5_9_a_eta",
    "exercise_5_9_amplitude",
    "exercise_5_10_a_eta",
    "exercise_5_10_amplitude",
    "exercise_5_10_period",
    "exercise_5_11_a_eta",
    "exercise_5_11_amplitude",
    "exercise_5_12_amplitude",
    "exercise_5_12_folds",
    "exercise_5_12_landings",
    "exercise_5_12_numerical_period",
    "exercise_5_12_period_coefficient",
    "read_formula",
]

