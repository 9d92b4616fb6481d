"""Relaxation oscillations of ``x'' + x + mu*phi(x)*x' = 0`` for large ``mu``.

The slow–fast analysis of textbook Sec. 5.4 (Eq. (5.34)) and Exercise 5.12, for any
polynomial ``phi`` that is negative between two simple zeros and positive outside them
(van der Pol: ``phi = x**2 - 1``; Exercise 5.12: ``phi = -(1 + x - x**2)``):

* **slow motion** (slow time ``eta = t/mu``, inertia dropped): ``x + phi(x)*x_eta = 0``,
  i.e. ``x_eta = -x/phi(x)``, with first integral ``S(x) = eta + const``, ``S' = -phi/x``;
* **folds**: the zeros of ``phi``, where ``x_eta`` is infinite;
* **jumps** (fast time ``mu*t``, restoring force dropped): ``x_tau + Phi(x) = const`` with
  ``Phi' = phi``; a jump leaves a fold at rest and ends at the other root of
  ``Phi(x) = Phi(fold)``;
* **period**: the slow times of the two branches, ``T ~ c*mu``; for van der Pol
  ``c = 3 - 2 ln 2``.

The next correction ``d*mu**(-1/3)`` comes from the Airy-function passage near each fold
(Dorodnitsyn's result for van der Pol: ``d = 3*alpha``, with ``alpha = 2.338107...`` the
magnitude of the first zero of ``Ai``). For a general ``phi`` the same local analysis gives,
per fold ``x_f`` with landing ``x_l``,
``alpha * (|phi'(x_f)| * |x_f| / 2)**(-1/3) * (1 + |x_f/x_l|)``: the trajectory leaves
the slow curve a distance ``alpha`` (in the fold's Airy scaling) beyond the fold, and the
landing branch then needs correspondingly longer to climb back.
"""

from __future__ import annotations

import dataclasses
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from scipy.special import ai_zeros

from oscillators.core import validate as val
from oscillators.core.formula import to_expression
from oscillators.core.symbols import X
from oscillators.core.system import System
from oscillators.models.self_excited import lienard_system

__all__ = [
    "AIRY_ALPHA",
    "AsymptoticRangeWarning",
    "RelaxationResult",
    "SlowBranch",
    "relaxation",
    "relaxation_system",
]

AIRY_ALPHA: float = float(-ai_zeros(1)[0][0])
"""Magnitude of the first zero of the Airy function Ai (2.338107...), from scipy."""

MU_MIN_ASYMPTOTIC = 5.0


class AsymptoticRangeWarning(UserWarning):
    """An asymptotic formula was evaluated outside the range where it is accurate.

    Examples
    --------
    >>> import warnings
    >>> from oscillators.asymptotics import AsymptoticRangeWarning, relaxation
    >>> r = relaxation("x**2 - 1")
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("error", AsymptoticRangeWarning)
    ...     try:
    ...         r.period(2.0)                       # mu = 2 is far from large
    ...     except AsymptoticRangeWarning as warning:
    ...         print(warning)
    the relaxation period is an expansion for large mu; mu = 2 < 5 is outside its range
    """


@dataclass(frozen=True)
class SlowBranch:
    """One slow segment of the relaxation cycle, from a landing point to a fold.

    Attributes
    ----------
    start, end : sympy.Expr
        Where the slow motion begins (a jump's landing point) and ends (a fold).
    duration : sympy.Expr
        Its length in slow time ``eta = t/mu``: ``S(end) - S(start)``.

    Examples
    --------
    >>> from oscillators.asymptotics import relaxation
    >>> upper, lower = relaxation("x**2 - 1").branches       # van der Pol
    >>> upper
    SlowBranch(start=2, end=1, duration=3/2 - log(2))
    >>> lower.start, lower.end, lower.duration == upper.duration
    (-2, -1, True)
    """

    start: sp.Expr
    end: sp.Expr
    duration: sp.Expr


@dataclass(frozen=True)
class RelaxationResult:
    """Slow–fast analysis of ``x'' + x + mu*phi(x)*x' = 0`` for large ``mu``.

    Attributes
    ----------
    phi : sympy.Expr
        The damping coefficient function, in ``x``.
    slow_equation : sympy.Expr
        The right-hand side of the slow equation ``x_eta = -x/phi(x)``, ``eta = t/mu``.
    slow_integral : sympy.Expr
        ``S(x)`` with ``S(x) = eta + const`` along slow motion (``S' = -phi/x``).
    fast_integral : sympy.Expr
        ``Phi(x)`` with ``x_tau + Phi(x) = const`` during a jump (``Phi' = phi``,
        ``Phi(0) = 0``, ``tau = mu*t``).
    folds : tuple of sympy.Expr
        The two zeros of ``phi``, ascending (exact).
    landings : tuple of sympy.Expr
        ``landings[i]`` is where the jump leaving ``folds[i]`` ends (exact when possible).
    branches : tuple of SlowBranch
        The two slow segments of the cycle.
    period_coefficient : sympy.Expr
        ``c`` in ``T ~ c*mu`` (exact), the total slow time of one cycle.
    correction_coefficient : float
        ``d`` in ``T ~ c*mu + d*mu**(-1/3)``; ``3*alpha`` for van der Pol.
    airy_alpha : float
        ``alpha = |a_1|``, the first zero of Ai.

    Examples
    --------
    >>> from oscillators.asymptotics import relaxation
    >>> r = relaxation("x**2 - 1")                             # van der Pol
    >>> r.slow_equation, r.fast_integral
    (x/(1 - x**2), x**3/3 - x)
    >>> r.fold_values, r.landing_values, r.amplitude
    ((-1.0, 1.0), (2.0, -2.0), 2.0)
    >>> round(r.correction_coefficient / r.airy_alpha, 12)     # Dorodnitsyn: d = 3 alpha
    3.0
    """

    phi: sp.Expr
    slow_equation: sp.Expr
    slow_integral: sp.Expr
    fast_integral: sp.Expr
    folds: tuple[sp.Expr, sp.Expr]
    landings: tuple[sp.Expr, sp.Expr]
    branches: tuple[SlowBranch, SlowBranch]
    period_coefficient: sp.Expr
    correction_coefficient: float
    airy_alpha: float

    @property
    def fold_values(self) -> tuple[float, float]:
        """The folds as floats."""
        return (float(self.folds[0]), float(self.folds[1]))

    @property
    def landing_values(self) -> tuple[float, float]:
        """The landing points as floats."""
        return (float(self.landings[0]), float(self.landings[1]))

    @property
    def amplitude(self) -> float:
        """The largest ``|x|`` on the cycle (the farther landing point)."""
        return max(abs(v) for v in self.landing_values)

    def period(self, mu: Any, terms: int = 1) -> np.ndarray | float:
        """Asymptotic period ``c*mu`` (``terms=1``) or ``c*mu + d*mu**(-1/3)`` (``terms=2``).

        Warns with :class:`AsymptoticRangeWarning` for ``mu < 5``, where the expansion in
        ``1/mu`` is not accurate (the leading term is still ~15 % off at ``mu = 10``).
        """
        terms = val.integer("terms", terms, low=1)
        if terms > 2:
            raise ValueError(f"terms must be 1 or 2, got {terms}")
        m = val.real_array("mu", mu)
        if not np.all(np.isfinite(m)) or np.any(m <= 0):
            raise ValueError(f"mu must be finite and > 0, got {mu!r}")
        if np.any(m < MU_MIN_ASYMPTOTIC):
            warnings.warn(
                f"the relaxation period is an expansion for large mu; mu = {np.min(m):g} < "
                f"{MU_MIN_ASYMPTOTIC:g} is outside its range",
                AsymptoticRangeWarning,
                stacklevel=2,
            )
        out = float(self.period_coefficient) * m
        if terms == 2:
            out = out + self.correction_coefficient * m ** (-1.0 / 3.0)
        return float(out) if out.ndim == 0 else out


def _polynomial(phi: Any) -> sp.Poly:
    expr = to_expression(phi, {"x": X}, "phi")
    if not expr.is_polynomial(X):
        raise ValueError(f"phi must be a polynomial in x, got {expr}")
    expr = sp.nsimplify(sp.expand(expr), rational=True)
    poly = sp.Poly(expr, X)
    if not all(c.is_Rational for c in poly.all_coeffs()):
        raise ValueError(f"phi must have rational (or float) coefficients, got {expr}")
    return poly


def _folds(poly: sp.Poly) -> tuple[sp.Expr, sp.Expr]:
    roots = sp.roots(poly, filter="R") if poly.degree() <= 4 else {}
    if not roots or sum(roots.values()) != len(sp.real_roots(poly)):
        roots = {}
        for r in sp.real_roots(poly):
            roots[r] = roots.get(r, 0) + 1
    if len(roots) != 2 or any(m != 1 for m in roots.values()):
        raise ValueError(
            "phi must have exactly two simple real zeros (a van der Pol-like damping), "
            f"got zeros {sorted(roots, key=float)} of {poly.as_expr()}"
        )
    low, high = sorted(roots, key=float)
    phi = poly.as_expr()
    outside = (float(phi.subs(X, low - 1)), float(phi.subs(X, high + 1)))
    if not (float(low) < 0 < float(high)) or min(outside) <= 0:
        raise ValueError(
            "phi must be negative between its zeros, which must enclose x = 0, and positive "
            f"outside them (energy fed in near the origin, removed far out); got {phi}"
        )
    return sp.nsimplify(sp.radsimp(low)), sp.nsimplify(sp.radsimp(high))


def _landing(fast: sp.Expr, fold: sp.Expr, direction: int) -> sp.Expr:
    """Nearest other root of Phi(x) = Phi(fold) in the direction of the jump."""
    level = sp.expand(fast - fast.subs(X, fold))
    poly = sp.Poly(level, X, extension=True)
    quotient, remainder = sp.div(poly, sp.Poly((X - fold) ** 2, X, extension=True))
    if any(abs(complex(c)) > 1e-12 for c in remainder.all_coeffs()):
        raise ValueError(f"internal error: {fold} is not a double root of the jump level")
    candidates: list[sp.Expr] = []
    if quotient.degree() == 1:
        c1, c0 = quotient.all_coeffs()
        candidates = [sp.radsimp(sp.simplify(-c0 / c1))]
    elif quotient.degree() > 1:
        candidates = [r for r in quotient.nroots() if abs(sp.im(r)) < 1e-12]
        candidates = [sp.re(r) for r in candidates]
    ahead = [c for c in candidates if direction * (float(c) - float(fold)) > 0]
    if not ahead:
        raise ValueError(f"the jump from the fold x = {fold} never comes to rest")
    return min(ahead, key=lambda c: abs(float(c) - float(fold)))


def _slow_integral(phi: sp.Expr) -> sp.Expr:
    """S(x) = -integral phi(x)/x dx with ln|x| for the 1/x part."""
    c0 = phi.subs(X, 0)
    rest = sp.cancel((phi - c0) / X)
    return sp.expand(-c0 * sp.log(sp.Abs(X)) - sp.integrate(rest, X))


def _fold_correction(phi: sp.Expr, fold: sp.Expr, landing: sp.Expr) -> float:
    curvature = abs(float(sp.diff(phi, X).subs(X, fold))) / 2
    xf, xl = abs(float(fold)), abs(float(landing))
    return AIRY_ALPHA * (curvature * xf) ** (-1.0 / 3.0) * (1.0 + xf / xl)


def relaxation(phi: Any) -> RelaxationResult:
    """Slow–fast (relaxation) analysis of ``x'' + x + mu*phi(x)*x' = 0``, ``mu`` large.

    Parameters
    ----------
    phi : sympy.Expr or str
        A polynomial in ``x`` with rational (or float) coefficients, negative between two
        simple zeros that enclose 0 and positive outside: ``x**2 - 1`` (van der Pol,
        textbook Eq. (5.34)) or ``"-(1 + x - x^2)"`` (textbook Exercise 5.12).

    Returns
    -------
    RelaxationResult
        Slow equation and its first integral, the fast first integral, folds, landings,
        the two slow branches, ``period_coefficient`` ``c`` (``T ~ c*mu``) and
        ``period(mu)``.

    Raises
    ------
    ValueError
        If ``phi`` is not such a polynomial in ``x`` alone.

    Examples
    --------
    >>> r = relaxation("x**2 - 1")
    >>> r.slow_integral, r.folds, r.landings
    (-x**2/2 + log(Abs(x)), (-1, 1), (2, -2))
    >>> r.period_coefficient
    3 - 2*log(2)
    >>> round(r.period(100.0), 3), round(r.period(100.0, terms=2), 3)
    (161.371, 162.882)
    """
    poly = _polynomial(phi)
    expr = poly.as_expr()
    low, high = _folds(poly)
    fast = sp.integrate(expr, X)
    landing_low = _landing(fast, low, +1)  # the left fold is reached moving right
    landing_high = _landing(fast, high, -1)
    if not (float(landing_low) > float(high) and float(landing_high) < float(low)):
        raise ValueError(f"the jumps of phi = {expr} do not land on the outer slow branches")
    slow = _slow_integral(expr)

    def duration(start: sp.Expr, end: sp.Expr) -> sp.Expr:
        value = sp.simplify(sp.expand_log(slow.subs(X, end) - slow.subs(X, start), force=True))
        if float(value) <= 0:
            raise ValueError(f"the slow motion of phi = {expr} does not run from {start} to {end}")
        return value

    branches = (
        SlowBranch(start=landing_low, end=high, duration=duration(landing_low, high)),
        SlowBranch(start=landing_high, end=low, duration=duration(landing_high, low)),
    )
    c = sp.expand_log(sp.simplify(branches[0].duration + branches[1].duration), force=True)
    d = _fold_correction(expr, low, landing_low) + _fold_correction(expr, high, landing_high)
    return RelaxationResult(
        phi=expr,
        slow_equation=X / sp.expand(-expr),
        slow_integral=slow,
        fast_integral=sp.expand(fast),
        folds=(low, high),
        landings=(landing_low, landing_high),
        branches=branches,
        period_coefficient=c,
        correction_coefficient=d,
        airy_alpha=AIRY_ALPHA,
    )


def relaxation_system(phi: Any, mu: float) -> System:
    """The oscillator ``x'' + x + mu*phi(x)*x' = 0`` for a polynomial ``phi``.

    ``phi`` is given as for :func:`~oscillators.asymptotics.relaxation.relaxation` (van der Pol:
    ``"x**2 - 1"``; textbook Exercise 5.12: ``"-(1 + x - x**2)"``). The system carries
    ``params={"mu": mu}`` and the stiffness hint ``max(1, mu)``, so that
    :func:`~oscillators.analysis.cycles.limit_cycle` integrates it in Liénard coordinates when
    ``mu`` is large.

    Parameters
    ----------
    phi : str or sympy expression
        A polynomial in ``x`` accepted by ``relaxation``.
    mu : float
        ``mu > 0``.

    Examples
    --------
    >>> s = relaxation_system("-(1 + x - x**2)", 10.0)
    >>> float(s.accel(1.0, 1.0)), s.params
    (9.0, {'mu': 10.0})
    """
    mu = val.positive("mu", mu)
    result = phi if isinstance(phi, RelaxationResult) else relaxation(phi)
    system = lienard_system(mu * result.phi, X, stiffness=max(1.0, mu))
    equation = rf"\ddot x + x + {mu:g}\left({sp.latex(result.phi)}\right)\dot x = 0"
    return dataclasses.replace(
        system, name="relaxation oscillator", params={"mu": mu}, equation=equation
    )
