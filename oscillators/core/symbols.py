"""The SymPy symbols that the symbolic modules share.

One definition of each, so that expressions built by different modules (a Lindstedt
series, an averaged equation, a checker's reading of a student's answer) combine and
compare: SymPy symbols are equal only when both name and assumptions agree.

- ``X``, ``V``: the coordinate and the velocity (real);
- ``TAU``: the stretched time ``omega*t`` (real); ``A``: an amplitude (positive);
  ``EPS``: the small parameter, printed ``epsilon`` (real);
- ``THETA``: an angle (real); ``DELTA``: a damping ratio (positive);
- ``EPS_REAL``, ``A_REAL``, ``M``: the real symbols ``eps``, ``a``, ``m`` in which the
  exact Duffing solution ``a cn(bt, m)`` and its series are derived (textbook
  Eqs. (5.11)-(5.13)); ``a`` is not assumed positive there, as in the textbook.

Examples
--------
>>> from oscillators.core.symbols import A, EPS, X
>>> (EPS * A**2 * X).free_symbols == {A, EPS, X}
True
>>> A.is_positive, EPS.is_positive
(True, None)
"""

from __future__ import annotations

import sympy

__all__ = ["A_REAL", "DELTA", "EPS", "EPS_REAL", "TAU", "THETA", "A", "M", "V", "X"]

X = sympy.Symbol("x", real=True)
V = sympy.Symbol("v", real=True)
TAU = sympy.Symbol("tau", real=True)
A = sympy.Symbol("a", positive=True)
EPS = sympy.Symbol("epsilon", real=True)
THETA = sympy.Symbol("theta", real=True)
DELTA = sympy.Symbol("delta", positive=True)
EPS_REAL, A_REAL, M = sympy.symbols("eps a m", real=True)
