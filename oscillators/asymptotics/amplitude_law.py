"""The slow evolution ``a(eta)`` of the averaged amplitude equation ``da/d(eta) = a_eta(a)``.

In closed form when ``a_eta = p*a - q*a**n`` (a Bernoulli equation, van der Pol: textbook
Eq. (5.33)), otherwise by integrating the equation numerically.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from oscillators.core.symbols import A

__all__ = ["A0", "ETA", "bernoulli_law", "bernoulli_values", "integrate_amplitude"]

#: The initial amplitude ``a(0)`` in :func:`bernoulli_law`.
A0 = sp.Symbol("a_0", positive=True)

#: The slow time ``eta = eps*tau`` in :func:`bernoulli_law`.
ETA = sp.Symbol("eta", nonnegative=True)

Array = np.ndarray


def bernoulli_law(a_eta: sp.Expr) -> tuple[sp.Expr, tuple[float, float, float]] | None:
    """Recognise ``a_eta = p*a - q*a**n``; return the law ``a(eta)`` and ``(p, q, n - 1)``.

    Parameters
    ----------
    a_eta : sympy.Expr
        The amplitude equation in the amplitude symbol ``a`` of
        :mod:`oscillators.core.symbols`.

    Returns
    -------
    (sympy.Expr, (float, float, float)) or None
        The solution with ``a(0) = a_0`` (symbols :data:`A0`, :data:`ETA`) and the numbers
        for :func:`bernoulli_values`; None for an equation of another type.

    Examples
    --------
    >>> from oscillators.core.symbols import A
    >>> law, pqk = bernoulli_law(A * (4 - A**2) / 8)          # van der Pol
    >>> law
    2*a_0*exp(eta/2)/sqrt(a_0**2*exp(eta) - a_0**2 + 4)
    >>> pqk
    (0.5, 0.125, 2.0)
    >>> bernoulli_law(A - A**2 + A**3) is None
    True
    """
    expr = sp.expand(a_eta)
    terms: dict[sp.Expr, sp.Expr] = {}
    for term in sp.Add.make_args(expr):
        coeff, power = term.as_independent(A, as_Add=False)
        if power == 1:
            n = sp.Integer(0)
        else:
            base, n = power.as_base_exp()
            if base != A or not n.is_Rational:
                return None
        if coeff.free_symbols:
            return None
        terms[n] = terms.get(n, sp.S.Zero) + coeff
    p = terms.pop(sp.Integer(1), sp.S.Zero)
    if len(terms) > 1:
        return None
    if not terms:
        return A0 * sp.exp(p * ETA), (float(p), 0.0, 0.0)
    ((n, c),) = terms.items()
    q, k = -c, n - 1
    z0 = A0 ** (-k)
    z = q / p + (z0 - q / p) * sp.exp(-k * p * ETA) if p != 0 else z0 + k * q * ETA
    return sp.simplify(z ** (-1 / k)), (float(p), float(q), float(k))


def bernoulli_values(p: float, q: float, k: float, a0: float, etas: Array) -> Array:
    """``a(eta)`` for ``a' = p*a - q*a**(k+1)`` (``k = 0``: ``a' = p*a``), via ``z = a**(-k)``.

    Raises
    ------
    ValueError
        When the amplitude grows without bound (or overflows) within ``etas``.

    Examples
    --------
    >>> import numpy as np
    >>> np.round(bernoulli_values(0.5, 0.125, 2.0, 4.0, np.array([0.0, 1.0, 50.0])), 6)
    array([4.      , 2.350356, 2.      ])
    """
    with np.errstate(over="ignore"):
        if k == 0:
            out = a0 * np.exp(p * etas)
        else:
            z0 = a0 ** (-k)
            if p == 0:
                z = z0 + k * q * etas
            elif z0 == q / p:
                z = np.full_like(etas, z0)
            else:
                z = q / p + (z0 - q / p) * np.exp(-k * p * etas)
            if k > 0 and np.any(z <= 0):
                bad = etas[z <= 0].min()
                raise ValueError(f"the amplitude grows without bound by eta = {bad:g}")
            out = z ** (-1.0 / k) if k > 0 else np.maximum(z, 0.0) ** (-1.0 / k)
    if not np.all(np.isfinite(out)):
        raise ValueError("the amplitude overflows: eta is too large for this growth rate")
    return out


def integrate_amplitude(rate: Callable[[Array], Array], a0: float, etas: Array) -> Array:
    """``a(eta)`` from ``a(0) = a0`` by integrating ``da/d(eta) = rate(a)`` (``solve_ivp``).

    ``etas`` may be unsorted; an amplitude that reaches zero stays there.

    Raises
    ------
    ValueError
        When the amplitude grows without bound.

    Examples
    --------
    >>> import numpy as np
    >>> a = integrate_amplitude(lambda a: a * (4 - a**2) / 8, 4.0, np.array([1.0, 0.0]))
    >>> np.round(a, 6)
    array([2.350356, 4.      ])
    """
    order = np.argsort(etas)
    t_eval = etas[order]
    out = np.zeros_like(t_eval)
    if t_eval.size == 0 or t_eval[-1] == 0:
        out[:] = a0
        return out[np.argsort(order)]

    def rhs(_: float, y: Array) -> Array:
        return rate(np.maximum(y, 0.0))

    def hits_zero(_: float, y: Array) -> float:
        return float(y[0])

    def escapes(_: float, y: Array) -> float:
        return float(y[0] - 1e6 * max(1.0, a0))

    hits_zero.terminal = True  # type: ignore[attr-defined]
    escapes.terminal = True  # type: ignore[attr-defined]
    sol = solve_ivp(
        rhs,
        (0.0, t_eval[-1]),
        [a0],
        t_eval=t_eval,
        events=(hits_zero, escapes),
        rtol=1e-9,
        atol=1e-12,
    )
    if sol.t_events[1].size:
        raise ValueError(f"the amplitude grows without bound near eta = {sol.t_events[1][0]:g}")
    if not sol.success:
        raise RuntimeError(f"integrating the amplitude equation failed: {sol.message}")
    out[: sol.y.shape[1]] = sol.y[0]
    return np.maximum(out, 0.0)[np.argsort(order)]
