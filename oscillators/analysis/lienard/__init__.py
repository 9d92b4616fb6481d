"""Liénard's theorem, hypothesis by hypothesis, for ``x'' + f(x) x' + g(x) = 0``.

The theorem (textbook Section 5.3, Eq. (5.24)) guarantees exactly one limit cycle, and a
stable one, when

1. ``f`` and ``g`` are continuously differentiable;
2. ``g`` is odd and ``g(x) > 0`` for ``x > 0``;
3. ``f`` is even;
4. ``F(x) = int_0^x f`` has exactly one positive zero ``b``, is negative on ``(0, b)``,
   positive and nondecreasing for ``x > b``, and ``F(x) -> oo`` as ``x -> oo``.

:func:`lienard_conditions` decides each hypothesis with SymPy (``solveset`` over the reals,
``limit``, ``continuous_domain``) and, where SymPy cannot decide, falls back to dense
sampling and says so in the reason. Symbols other than ``x`` are parameters, assumed
positive (or substituted with ``params``). Text input is read by the shared whitelist
grammar of :mod:`oscillators.core.formula` (numbers, ``x``, parameter names, ``+ - * / ** ^``,
and named functions): it is never evaluated, nor handed to ``sympify``.

The package holds one idea per module, all in ``oscillators.analysis.lienard``:
``conditions`` (the entry point, and the reading of ``f`` and ``g``), ``results`` (the
result classes :class:`Hypothesis` and :class:`LienardConditions`), ``f_and_g``
(hypotheses 1-3), ``antiderivative`` (hypothesis 4, on ``F``) and ``sampling`` (the
numerical fallback both use).

Examples
--------
>>> res = lienard_conditions("mu*(x^2 - 1)", "x")
>>> res.holds, res.b, res.F
(True, sqrt(3), mu*x**3/3 - mu*x)
"""

from oscillators.analysis.lienard.conditions import lienard_conditions, parse_expression
from oscillators.analysis.lienard.results import Hypothesis, LienardConditions

__all__ = ["Hypothesis", "LienardConditions", "lienard_conditions", "parse_expression"]
