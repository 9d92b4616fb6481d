"""The questions of the student edition (:data:`QUESTIONS`): prompt, checker and parameters."""

from __future__ import annotations

import inspect
import re
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

from oscillators.teaching.check import (
    averaging,
    braking,
    froude,
    hoop,
    pendulum,
    relaxation,
    series,
    turbulent,
)
from oscillators.teaching.check._result import CheckResult
from oscillators.teaching.check._variants import VARIANTS, Range
from oscillators.teaching.check.relaxation import PHI_DEFAULT

__all__ = ["CHECKERS", "QUESTIONS", "Question"]


def _natural(name: str) -> list[int | str]:
    return [int(s) if s.isdigit() else s for s in re.split(r"(\d+)", name)]


#: Every checker by name (``"exercise_5_3_period"``), in exercise order.
CHECKERS: dict[str, Callable[..., CheckResult]] = dict(sorted(
    ((name, fn) for module in (hoop, series, pendulum, braking, turbulent, froude, averaging,
                                relaxation)
     for name, fn in vars(module).items() if name.startswith("exercise_") and callable(fn)),
    key=lambda item: _natural(item[0])))


@dataclass(frozen=True)
class Question:
    """One question of the student edition.

    Attributes
    ----------
    exercise : str
        ``"5.1"`` … ``"5.12"``.
    key : str
        A short name, unique within the exercise (``"period"``).
    prompt : str
        The question, in MyST Markdown (it never states the answer).
    checker : str
        The name of the checker in :mod:`oscillators.teaching.check`.
    params : dict
        Keyword arguments passed to the checker (the exercise's parameters).
    answer_format : str
        What kind of answer is expected ("a number", "a formula in eps and a", ...).

    ``{{name}}`` in the prompt stands for the parameter ``name``; :meth:`text` fills it in,
    so that a prompt always shows the values the checker uses.

    Examples
    --------
    >>> q = QUESTIONS["5.3"][2]
    >>> q.call()
    'osc.check.exercise_5_3_period(answer, eps=0.1, x0=1.0)'
    >>> print(q.with_params(eps=0.2).text()[:41])
    The period for $\\varepsilon = 0.2$, $x(0)
    >>> q.check(None).status
    'no answer'
    >>> sorted(q.ranges()), q.check(q.with_params(eps=0.12).reference(), eps=0.12).correct
    (['eps', 'x0'], True)
    """

    exercise: str
    key: str
    prompt: str
    checker: str
    params: dict[str, Any] = field(default_factory=dict)
    answer_format: str = "a number"

    def check(self, answer: Any, **overrides: Any) -> CheckResult:
        """Run the checker on ``answer`` with the registered (or overridden) parameters."""
        return CHECKERS[self.checker](answer, **{**self.params, **overrides})

    def text(self) -> str:
        """The prompt with the parameter values filled in."""

        def value(match: re.Match) -> str:
            v = self.params[match.group(1)]
            return f"{v:g}" if isinstance(v, float) else str(v)

        return re.sub(r"\{\{(\w+)\}\}", value, self.prompt)

    def call(self, variable: str = "answer") -> str:
        """The Python call of the checker, as written into the student notebook.

        It uses the notebooks' one import form, ``import oscillators as osc``.
        """
        args = "".join(f", {k}={v!r}" for k, v in self.params.items())
        return f"osc.check.{self.checker}({variable}{args})"

    def ranges(self) -> dict[str, Range]:
        """The ranges its checker declares valid for variants of this question (``{}`` if
        none): see :func:`oscillators.teaching.check._variants.variants`."""
        declared = VARIANTS.get(self.checker)
        return dict(declared.ranges(self.params)) if declared else {}

    def reference(self) -> Any:
        """The right answer for the current parameters, from the checker's declaration
        (``LookupError`` for a checker that declares none)."""
        declared = VARIANTS.get(self.checker)
        if declared is None:
            raise LookupError(f"{self.checker} declares no variants and no reference")
        return declared.reference(**self.params)

    def with_params(self, **params: Any) -> Question:
        """A copy with some parameters changed (``ValueError`` for unknown names)."""
        accepted = inspect.signature(CHECKERS[self.checker]).parameters
        unknown = [k for k in params if k not in accepted or k == "answer"]
        if unknown:
            raise ValueError(f"{self.checker} has no parameter(s) {unknown}")
        return replace(self, params={**self.params, **params})


def _q(exercise: str, key: str, checker: str, prompt: str, fmt: str = "a number",
       **params: Any) -> Question:
    return Question(exercise, key, prompt, checker, params, fmt)


_NUM = "a number"

_F_EA = "a formula in `eps` and `a`, as a string"

_TYPE = "the type in words, e.g. \"unstable node\""

_LIST = "a list of numbers"

QUESTIONS: dict[str, list[Question]] = {
    "5.1": [
        _q("5.1", "angle", "exercise_5_1_equilibrium_angle",
           "For $\\omega = {{omega}}$ the bead has an equilibrium off the axis at $\\theta_0 > 0$. "
           "What is $\\theta_0$ in radians?", omega=2.0),
        _q("5.1", "bifurcation", "exercise_5_1_bifurcation_omega",
           "At which spin rate $\\omega$ do the off-axis equilibria appear?"),
        _q("5.1", "type-bottom", "exercise_5_1_equilibrium_type",
           "What type of fixed point is the bottom of the hoop, $\\theta = {{theta}}$, for "
           "$\\omega = {{omega}}$?", _TYPE, omega=2.0, theta=0.0),
        _q("5.1", "type-off-axis", "exercise_5_1_equilibrium_type",
           "And the off-axis equilibrium $\\theta_0$ for $\\omega = {{omega}}$?", _TYPE, omega=2.0,
           theta="off-axis"),
        _q("5.1", "potential", "exercise_5_1_potential",
           "Give the modified potential $\\tilde U(\\theta)$ (per unit $mgr$) for "
           "$\\omega = {{omega}}$; an additive constant does not matter.",
           "a formula in `theta` as a string (or a Python function of θ)", omega=2.0),
    ],
    "5.2": [
        _q("5.2", "omega2", "exercise_5_2_omega2",
           "The second frequency correction $\\omega_2$ of Duffing's equation "
           "(with its factor $\\varepsilon^2$).", _F_EA, g="x**3"),
        _q("5.2", "period", "exercise_5_2_period",
           "The period $T$ to second order in $\\varepsilon$.", _F_EA + " (use `pi`)",
           g="x**3"),
    ],
    "5.3": [
        _q("5.3", "energy", "exercise_5_3_energy",
           "The energy $E_0$ of the motion released from rest at $x(0) = {{x0}}$, "
           "$\\varepsilon = {{eps}}$.", eps=0.1, x0=1.0),
        _q("5.3", "turning-point", "exercise_5_3_turning_point",
           "The other turning point $x_m$ of this orbit.", eps=0.1, x0=1.0),
        _q("5.3", "period", "exercise_5_3_period",
           "The period for $\\varepsilon = {{eps}}$, $x(0) = {{x0}}$, by numerical "
           "quadrature of textbook Eq. (5.3).", eps=0.1, x0=1.0),
        _q("5.3", "x1", "exercise_5_3_x1",
           "The first correction $x_1(\\tau)$ of the variational-asymptotic method, with "
           "$x_1(0) = x_1'(0) = 0$.", "a formula in `eps`, `a` and `tau`, as a string",
           g="x**2"),
        _q("5.3", "omega2", "exercise_5_3_omega2",
           "The second frequency correction $\\omega_2$ (with its factor "
           "$\\varepsilon^2$).", _F_EA, g="x**2"),
        _q("5.3", "series-period", "exercise_5_3_series_period",
           "The period from the second-order series, for $\\varepsilon = {{eps}}$, "
           "$a = {{x0}}$.",
           eps=0.1, x0=1.0),
    ],
    "5.4": [
        _q("5.4", "type-underdamped", "exercise_5_4_fixed_point_type",
           "Type of the fixed point $(0, 0)$ for $\\delta = {{delta}}$.", _TYPE, delta=0.5, n=0),
        _q("5.4", "type-overdamped", "exercise_5_4_fixed_point_type",
           "Type of the fixed point $(0, 0)$ for $\\delta = {{delta}}$.", _TYPE, delta=2.0, n=0),
        _q("5.4", "type-top", "exercise_5_4_fixed_point_type",
           "Type of the fixed point $(\\pi, 0)$ for $\\delta = {{delta}}$.", _TYPE, delta=0.5, n=1),
        _q("5.4", "eigenvalues", "exercise_5_4_saddle_eigenvalues",
           "The two eigenvalues of the linearisation at $(\\pi, 0)$ for $\\delta = {{delta}}$.",
           "a list of two numbers (or two formula strings in `delta`)", delta=0.5),
        _q("5.4", "critical", "exercise_5_4_critical_delta",
           "The damping ratio $\\delta$ at which $(0, 0)$ changes from a focus to a node."),
    ],
    "5.5": [
        _q("5.5", "turning-points", "exercise_5_5_turning_points",
           "The positions (cm) where the mass is momentarily at rest, from the release "
           "$x_0 = {{x0}}$ cm up to and including the position where it stays.", _LIST,
           k=2.0, f=1.0, half_width=1.0, x0=-3.0),
        _q("5.5", "energies", "exercise_5_5_energies",
           "The energies (N·cm) at these positions.", _LIST,
           k=2.0, f=1.0, half_width=1.0, x0=-3.0),
        _q("5.5", "half-vibrations", "exercise_5_5_half_vibrations",
           "The number of half vibrations.", "a whole number",
           k=2.0, f=1.0, half_width=1.0, x0=-3.0),
        _q("5.5", "sticky-zone", "exercise_5_5_sticky_half_width",
           "Half the width (cm) of the sticky zone, where a mass at rest stays at rest.",
           k=2.0, f=1.0, half_width=1.0),
    ],
    "5.6": [
        _q("5.6", "first", "exercise_5_6_first_turning_angle",
           "With $c = {{c}}$ ($\\omega_0 = 1$) the pendulum is released from rest at "
           "$\\varphi_0 = {{phi0}}$ rad. At which angle does it first come to rest?",
           c=0.5, phi0=-3.0),
        _q("5.6", "sequence", "exercise_5_6_turning_angles",
           "The first {{n}} turning angles after the release.", _LIST, c=0.5, phi0=-3.0, n=4),
    ],
    "5.7": [
        _q("5.7", "angle", "exercise_5_7_fixed_point_angle",
           "With the textbook's friction law (Fig. 5.14, $r_0 = {{r0}}$), $v_0 = {{v0}}$, "
           "$\\delta = {{delta}}$ and $\\omega_0 = {{omega0}}$: the equilibrium angle "
           "$\\varphi_0$.",
           v0=0.5, delta=0.01, omega0=2.0, r0=1.0),
        _q("5.7", "type", "exercise_5_7_fixed_point_type",
           "The type of this equilibrium (does the pendulum excite itself?).", _TYPE,
           v0=0.5, delta=0.01, omega0=2.0, r0=1.0),
        _q("5.7", "threshold", "exercise_5_7_detachment_threshold",
           "The largest threshold $r_0$ for which the pendulum can still detach from the "
           "shaft.", v0=0.5, delta=0.01, omega0=2.0),
    ],
    "5.8": [
        _q("5.8", "a-eta", "exercise_5_8_a_eta",
           "The averaged amplitude equation $a_{,\\eta} = F(a)$: give $F(a)$.",
           "a formula in `a` as a string (`besselj(n, a)` or `J1(a)` allowed)", f="sin(v)"),
        _q("5.8", "stable", "exercise_5_8_cycle_amplitudes",
           "The amplitudes of the {{count}} smallest stable limit cycles, in increasing "
           "order.", _LIST, f="sin(v)",
           count=2),
        _q("5.8", "unstable", "exercise_5_8_unstable_amplitude",
           "The amplitude of the unstable limit cycle between them.", f="sin(v)"),
    ],
    "5.9": [
        _q("5.9", "a-eta", "exercise_5_9_a_eta",
           "The averaged amplitude equation of Rayleigh's equation: give $a_{,\\eta}$ as a "
           "function of $a$.", "a formula in `a` as a string", f="(1 - v**2/3)*v"),
        _q("5.9", "amplitude", "exercise_5_9_amplitude",
           "The amplitude of its limit cycle for small $\\varepsilon$.", f="(1 - v**2/3)*v"),
    ],
    "5.10": [
        _q("5.10", "a-eta", "exercise_5_10_a_eta",
           "The averaged amplitude equation: give $a_{,\\eta}$ as a function of $a$.",
           "a formula in `a` as a string (use `pi`)", f="(1 - abs(x))*v"),
        _q("5.10", "amplitude", "exercise_5_10_amplitude",
           "The amplitude of the limit cycle for small $\\mu$.", f="(1 - abs(x))*v"),
        _q("5.10", "period", "exercise_5_10_period",
           "Its period (in units of the dimensionless time) for $\\mu = {{mu}}$, to first order.",
           f="(1 - abs(x))*v", mu=0.1),
    ],
    "5.11": [
        _q("5.11", "a-eta", "exercise_5_11_a_eta",
           "The averaged amplitude equation: give $a_{,\\eta}$ as a function of $a$.",
           "a formula in `a` as a string", f="(1 - x**4)*v"),
        _q("5.11", "amplitude", "exercise_5_11_amplitude",
           "The amplitude of the limit cycle for small $\\varepsilon$.", f="(1 - x**4)*v"),
    ],
    "5.12": [
        _q("5.12", "folds", "exercise_5_12_folds",
           "The two values of $x$ where the slow motion breaks down.",
           "a list of two numbers (or numeric expressions as strings)", phi=PHI_DEFAULT),
        _q("5.12", "landings", "exercise_5_12_landings",
           "The two values of $x$ where the jumps end.",
           "a list of two numbers (or numeric expressions as strings)", phi=PHI_DEFAULT),
        _q("5.12", "coefficient", "exercise_5_12_period_coefficient",
           "The coefficient $c$ of the asymptotic period $T \\approx c\\,\\mu$.",
           "a number (or a numeric expression such as a sum of logarithms)", phi=PHI_DEFAULT),
        _q("5.12", "numerical-period", "exercise_5_12_numerical_period",
           "The period of the limit cycle by numerical integration for $\\mu = {{mu}}$.",
           mu=10.0, phi=PHI_DEFAULT),
    ],
}
