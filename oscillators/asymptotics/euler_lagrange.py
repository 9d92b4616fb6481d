"""The equation of motion from a Lagrange function (SymPy's Euler-Lagrange equations).

The first step of the variational route (textbook Eq. (5.4)): from ``L(x, x', t)`` to
``d/dt dL/dx' - dL/dx = 0``, returned as the expression that must vanish.

Examples
--------
>>> import sympy
>>> t, eps = sympy.symbols("t eps")
>>> x = sympy.Function("x")(t)
>>> euler_lagrange(x.diff(t)**2 / 2 - x**2 / 2 - eps * x**4 / 4, x, t)
eps*x(t)**3 + x(t) + Derivative(x(t), (t, 2))
"""

from __future__ import annotations

import sympy
from sympy.calculus.euler import euler_equations

__all__ = ["euler_lagrange"]


def euler_lagrange(lagrangian: sympy.Expr, q: sympy.Function, t: sympy.Symbol) -> sympy.Expr:
    """The Lagrange equation ``d/dt ∂L/∂q' − ∂L/∂q`` (returned as an expression = 0).

    Parameters
    ----------
    lagrangian : sympy expression
        ``L(q, q', t)`` written with ``q = q(t)`` an undefined function.
    q : sympy function application
        The generalised coordinate, e.g. ``x(t)``.
    t : sympy symbol
        Time.

    Examples
    --------
    >>> t, k, m = sympy.symbols("t k m", positive=True)
    >>> x = sympy.Function("x")(t)
    >>> euler_lagrange(m * x.diff(t)**2 / 2 - k * x**2 / 2, x, t)
    k*x(t) + m*Derivative(x(t), (t, 2))
    """
    if not isinstance(lagrangian, sympy.Expr):
        raise ValueError("lagrangian must be a SymPy expression")
    if not isinstance(q, sympy.core.function.AppliedUndef):
        raise ValueError(f"q must be an undefined function of t such as x(t), got {q!r}")
    (eq,) = euler_equations(lagrangian, [q], [t])
    return sympy.simplify(-eq.lhs)
