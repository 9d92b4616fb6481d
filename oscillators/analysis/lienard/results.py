"""The results of the Liénard check: one :class:`Hypothesis` each, and their collection.

This module holds :class:`Hypothesis` (a verdict, its reason and how it was reached) and
:class:`LienardConditions` (all hypotheses of the theorem for one pair ``f``, ``g``, with
``F = int_0^x f`` and its positive zero ``b``), as
:func:`~oscillators.analysis.lienard.lienard_conditions` returns them.

Examples
--------
>>> h = Hypothesis("f_even", "f is even", True, "f(-x) = f(x)", "symbolic")
>>> h.holds, h.method
(True, 'symbolic')
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

__all__ = ["Hypothesis", "LienardConditions"]


@dataclass
class Hypothesis:
    """One hypothesis of Liénard's theorem.

    Attributes
    ----------
    name, statement : str
        Short name and the statement checked.
    holds : bool or None
        True / False, or None when it could not be decided (or does not apply).
    reason : str
        Why (a counterexample, the zero found, or how it was sampled).
    method : str
        ``"symbolic"``, ``"sampling"`` or ``"n/a"``.

    Examples
    --------
    >>> from oscillators.analysis.lienard import lienard_conditions
    >>> h = lienard_conditions("2*delta", "sin(x)").g_positive     # the damped pendulum
    >>> h.name, h.holds, h.method
    ('g_positive', False, 'symbolic')
    >>> h.statement, h.reason
    ('g(x) > 0 for x > 0', 'g <= 0 somewhere in x > 0 (e.g. x = 1 + pi)')
    """

    name: str
    statement: str
    holds: bool | None
    reason: str
    method: str


@dataclass
class LienardConditions:
    """The hypotheses of Liénard's theorem for ``x'' + f(x) x' + g(x) = 0``.

    Attributes
    ----------
    f, g, F : sympy expressions
        The damping coefficient, the restoring force and ``F = int_0^x f``.
    smooth, g_odd, g_positive, f_even : Hypothesis
        ``f, g`` continuously differentiable; ``g`` odd; ``g > 0`` for ``x > 0``; ``f``
        even.
    F_one_positive_zero, F_negative_below_b, F_increasing_above_b, F_unbounded : Hypothesis
        Exactly one positive zero ``b``; ``F < 0`` on ``(0, b)``; ``F > 0`` and
        nondecreasing for ``x > b``; ``F -> oo``.
    b : sympy expression or None
        The positive zero of ``F``.

    Examples
    --------
    >>> from oscillators.analysis.lienard import lienard_conditions
    >>> res = lienard_conditions("mu*(abs(x) - 1)", "x")           # textbook Exercise 5.10
    >>> res.holds, res.failed, res.b, res.b_value
    (False, ['smooth'], 2, 2.0)
    >>> [h.name for h in res.hypotheses][:4]
    ['smooth', 'g_odd', 'g_positive', 'f_even']
    """

    f: sp.Expr
    g: sp.Expr
    F: sp.Expr
    smooth: Hypothesis
    g_odd: Hypothesis
    g_positive: Hypothesis
    f_even: Hypothesis
    F_one_positive_zero: Hypothesis
    F_negative_below_b: Hypothesis
    F_increasing_above_b: Hypothesis
    F_unbounded: Hypothesis
    b: sp.Expr | None

    @property
    def hypotheses(self) -> list[Hypothesis]:
        """All hypotheses, in the textbook's order."""
        return [self.smooth, self.g_odd, self.g_positive, self.f_even, self.F_one_positive_zero,
                self.F_negative_below_b, self.F_increasing_above_b, self.F_unbounded]

    @property
    def holds(self) -> bool:
        """True when every hypothesis was established: then there is exactly one limit
        cycle, and it is stable."""
        return all(h.holds is True for h in self.hypotheses)

    @property
    def failed(self) -> list[str]:
        """Names of the hypotheses that fail."""
        return [h.name for h in self.hypotheses if h.holds is False]

    @property
    def b_value(self) -> float | None:
        """``b`` as a float (None when there is no unique positive zero or it has parameters)."""
        if self.b is None or self.b.free_symbols:
            return None
        return float(self.b)

    def __str__(self) -> str:
        mark = {True: "holds", False: "FAILS", None: "undecided"}
        lines = [f"Liénard check: f = {self.f}, g = {self.g}, F = {self.F}"]
        lines += [f"  {mark[h.holds]:9s} {h.statement}: {h.reason}" for h in self.hypotheses]
        lines.append(f"  => {'exactly one limit cycle, stable' if self.holds else 'not shown'}")
        return "\n".join(lines)
