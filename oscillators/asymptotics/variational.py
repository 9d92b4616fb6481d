"""The textbook's own route to the frequency: the variational-asymptotic method.

For ``x'' + x + eps*g(x) = 0`` the periodic solutions make the action (textbook Eq. (5.4))

    I = integral_0^2pi ( omega**2 x'**2 / 2 - x**2 / 2 - eps*G(x) ) dtau,   G' = g,

stationary. Step ``k`` (textbook Sec. 5.1 for ``k = 1``, Exercise 5.2 for ``k = 2``):

1. put ``x = x_0 + ... + x_k`` and ``omega = 1 + omega_1 + ... + omega_k`` into the
   integrand, counting ``x_j``, ``omega_j`` and ``eps`` as small of order ``j``, ``j``, 1;
2. keep the principal terms that contain the unknown ``x_k`` (``x_k'**2/2 - x_k**2/2`` and
   the cross terms linear in ``x_k``), dropping the rest;
3. integrate the ``(...)*x_k'`` terms by parts (periodicity removes the boundary terms);
4. insert the known ``x_0 = a cos(tau)``, ``x_1``, ..., keep the part of order ``k`` of the
   coefficient of ``x_k`` (the lower orders cancel by the previous steps) and write it as a
   cosine series: the *forcing* of a linear oscillator;
5. its ``cos(tau)`` coefficient is resonant: setting it to zero gives ``omega_k``;
6. ``x_k`` solves ``x_k'' + x_k = forcing`` with ``x_k(0) = x_k'(0) = 0``.

Every intermediate expression is returned, so that a notebook can display the derivation;
:func:`oscillators.asymptotics.lindstedt` computes the same series much faster to any order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from oscillators.asymptotics.lindstedt import rational_coefficients
from oscillators.core import validate as val
from oscillators.core.formula import to_expression
from oscillators.core.symbols import EPS, TAU, A, X

__all__ = ["VariationalResult", "VariationalStep", "action_integrand", "variational"]

MAX_ORDER = 4

OMEGA = sp.Symbol("omega", positive=True)

_E = sp.Dummy("E")  # exp(i*tau)


def _x(j: int) -> sp.Expr:
    return sp.Function(f"x_{j}")(TAU)


def _omega(j: int) -> sp.Symbol:
    return sp.Symbol(f"omega_{j}")


def _potential(g: sp.Expr) -> sp.Expr:
    return sp.integrate(g, X)


def action_integrand(g: Any) -> sp.Expr:
    """The integrand ``omega**2 x'**2/2 - x**2/2 - eps*G(x)`` of the action (5.4).

    ``x`` is the function ``x(tau)``; ``G`` is the potential of ``g`` with ``G(0) = 0``.

    Examples
    --------
    >>> action_integrand("x**3")
    -epsilon*x(tau)**4/4 + omega**2*Derivative(x(tau), tau)**2/2 - x(tau)**2/2
    """
    expr = to_expression(g, {"x": X}, "g")
    rational_coefficients(expr)
    xf = sp.Function("x")(TAU)
    potential = _potential(expr).subs(X, xf)
    return OMEGA**2 * sp.diff(xf, TAU) ** 2 / 2 - xf**2 / 2 - EPS * potential


def _harmonics(expr: sp.Expr) -> dict[int, sp.Expr]:
    """Cosine-series coefficients {n: c_n} (``sum c_n cos(n tau)``) of a cos polynomial."""

    def to_exp(arg: sp.Expr) -> sp.Expr:
        m = sp.simplify(arg / TAU)
        if not m.is_Integer:
            raise ValueError(f"unexpected harmonic {arg}")
        return (_E**m + _E ** (-m)) / 2

    expanded = sp.expand(expr.replace(sp.cos, to_exp))
    if expanded.has(TAU):
        raise ValueError(f"forcing is not a cosine polynomial: {expr}")
    coeffs: dict[int, sp.Expr] = {}
    for term in sp.Add.make_args(expanded):
        c, e = term.as_coeff_exponent(_E)
        n = int(e)
        coeffs[abs(n)] = coeffs.get(abs(n), sp.S.Zero) + c
    return {n: e for n, c in coeffs.items() if (e := sp.expand(c)) != 0}


def _cosine_series(coeffs: dict[int, sp.Expr]) -> sp.Expr:
    terms = []
    for n, c in sorted(coeffs.items()):
        terms.append(c * sp.cos(n * TAU))
    return sp.Add(*terms)


@dataclass(frozen=True)
class VariationalStep:
    """One step of the variational-asymptotic method, every stage kept for display.

    Attributes
    ----------
    k : int
        The step: it finds ``omega_k`` and ``x_k``.
    trial_x, trial_omega : sympy.Expr
        The trial forms ``x_0 + ... + x_k`` and ``1 + omega_1 + ... + omega_k``.
    functional : sympy.Expr
        The principal terms of the integrand that contain ``x_k``, before integration by
        parts (in the functions ``x_j(tau)`` and symbols ``omega_j``).
    by_parts : sympy.Expr
        The same after moving the derivatives off ``x_k'``.
    forcing : sympy.Expr
        The order-``k`` coefficient of ``x_k`` with ``x_0 ... x_{k-1}`` inserted, as a
        cosine series (``omega_1 ... omega_k`` left as symbols).
    integrand : sympy.Expr
        The reduced functional ``x_k'**2/2 - x_k**2/2 + forcing*x_k``.
    resonant : sympy.Expr
        The ``cos(tau)`` coefficient of ``forcing``; it must vanish.
    omega : sympy.Expr
        The solved ``omega_k`` (contains ``eps**k``).
    x : sympy.Expr
        ``x_k(tau)`` with ``x_k(0) = x_k'(0) = 0`` (contains ``eps**k``).

    Examples
    --------
    >>> from oscillators.asymptotics import variational
    >>> step = variational("x**3", order=1).steps[0]        # textbook Sec. 5.1
    >>> step.k, step.trial_x, step.trial_omega
    (1, x_0(tau) + x_1(tau), omega_1 + 1)
    >>> step.forcing
    -a**3*epsilon*cos(3*tau)/4 + (-3*a**3*epsilon/4 + 2*a*omega_1)*cos(tau)
    >>> step.omega, step.x
    (3*a**2*epsilon/8, -a**3*epsilon*cos(tau)/32 + a**3*epsilon*cos(3*tau)/32)
    """

    k: int
    trial_x: sp.Expr
    trial_omega: sp.Expr
    functional: sp.Expr
    by_parts: sp.Expr
    forcing: sp.Expr
    integrand: sp.Expr
    resonant: sp.Expr
    omega: sp.Expr
    x: sp.Expr


@dataclass(frozen=True)
class VariationalResult:
    """The variational-asymptotic steps ``1 .. order`` for ``x'' + x + eps*g(x) = 0``.

    Attributes
    ----------
    g : sympy.Expr
        The nonlinearity.
    lagrangian : sympy.Expr
        The integrand of the action, :func:`action_integrand`.
    steps : list of VariationalStep
        One per order.
    omega_terms, x_terms : list of sympy.Expr
        ``[1, omega_1, ...]`` and ``[a cos(tau), x_1, ...]`` (each with its ``eps**k``).
    omega : sympy.Expr
        Their sum, ``1 + omega_1 + ...``.

    Examples
    --------
    >>> from oscillators.asymptotics import variational
    >>> r = variational("x**3", order=1)
    >>> r.lagrangian
    -epsilon*x(tau)**4/4 + omega**2*Derivative(x(tau), tau)**2/2 - x(tau)**2/2
    >>> len(r.steps), r.omega, r.x_terms[0]
    (1, 3*a**2*epsilon/8 + 1, a*cos(tau))
    """

    g: sp.Expr
    lagrangian: sp.Expr
    steps: list[VariationalStep]
    omega_terms: list[sp.Expr]
    x_terms: list[sp.Expr]

    @property
    def omega(self) -> sp.Expr:
        """The frequency series ``1 + omega_1 + ... + omega_order``."""
        return sp.Add(*self.omega_terms)


def _principal_terms(g: sp.Expr, k: int) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Steps 1-3: the trial forms, the principal terms in x_k, and their by-parts form."""
    d = sp.Dummy("delta")
    trial = sp.Add(*[d**j * _x(j) for j in range(k + 1)])
    omega = 1 + sp.Add(*[d**j * _omega(j) for j in range(1, k + 1)])
    potential = _potential(g)
    lag = (
        omega**2 * sp.diff(trial, TAU) ** 2 / 2
        - trial**2 / 2
        - d * EPS * sp.expand(potential.subs(X, trial))
    )
    xk, dxk = _x(k), sp.diff(_x(k), TAU)
    kept = [t for t in sp.Add.make_args(sp.expand(lag)) if t.has(xk) and sp.degree(t, d) <= 2 * k]
    functional = sp.Add(*kept).subs(d, 1)
    p, q = sp.Dummy("p"), sp.Dummy("q")
    poly = sp.Poly(functional.subs(dxk, p).subs(xk, q), p, q)
    quadratic = sum((c * p**i * q**j for (i, j), c in poly.terms() if i + j == 2), sp.S.Zero)
    lin_dx = poly.coeff_monomial(p)
    lin_x = poly.coeff_monomial(q)
    by_parts = quadratic.subs({p: dxk, q: xk}) + (lin_x - sp.diff(lin_dx, TAU)) * xk
    trial_x = trial.subs(d, 1)
    return (trial_x, omega.subs(d, 1)), functional, by_parts


def _step(g: sp.Expr, k: int, omegas: list[sp.Expr], xs: list[sp.Expr]) -> VariationalStep:
    (trial_x, trial_omega), functional, by_parts = _principal_terms(g, k)
    xk = _x(k)
    coefficient = sp.expand(by_parts).coeff(xk)
    # step 4: insert the known x_j with the order counting (eps ~ d, omega_j ~ d**j)
    d = sp.Dummy("delta")
    known = {_x(j): xs[j].subs(EPS, d * EPS) for j in range(k)}
    counted = coefficient.subs(EPS, d * EPS)
    counted = counted.subs({_omega(j): d**j * _omega(j) for j in range(1, k + 1)})
    counted = sp.expand(counted.subs(known).doit())
    values = {_omega(j): omegas[j] for j in range(1, k)}
    for m in range(k):  # the lower orders must cancel with the previous results
        lower = sp.expand(counted.coeff(d, m).subs(values))
        if _harmonics(lower):
            raise ArithmeticError(f"order {m} does not cancel at step {k}: {lower}")
    order_k = counted.coeff(d, k)
    harmonics = _harmonics(order_k)
    forcing = _cosine_series(harmonics)
    resonant = sp.expand(harmonics.get(1, sp.S.Zero))
    solved = sp.solve(sp.Eq(resonant.subs(values), 0), _omega(k))
    if len(solved) != 1:
        raise ArithmeticError(f"cannot solve the resonance condition {resonant} = 0")
    omega_k = sp.expand(solved[0])
    # step 6: x_k'' + x_k = forcing without its resonant part, x_k(0) = x_k'(0) = 0
    values[_omega(k)] = omega_k
    rhs = {n: sp.expand(c.subs(values)) for n, c in harmonics.items() if n != 1}
    particular = {n: c / (1 - n**2) for n, c in rhs.items()}
    x_k = sp.Add(*[c * sp.cos(n * TAU) for n, c in particular.items()])
    x_k = sp.expand(x_k - sum(particular.values(), sp.S.Zero) * sp.cos(TAU))
    dxk = sp.diff(xk, TAU)
    integrand = dxk**2 / 2 - xk**2 / 2 + forcing * xk
    return VariationalStep(
        k=k,
        trial_x=trial_x,
        trial_omega=trial_omega,
        functional=functional,
        by_parts=by_parts,
        forcing=forcing,
        integrand=integrand,
        resonant=resonant,
        omega=omega_k,
        x=x_k,
    )


def variational(g: Any, order: int = 2) -> VariationalResult:
    """Run the variational-asymptotic method for ``x'' + x + eps*g(x) = 0``, ``x(0) = a``.

    Parameters
    ----------
    g : sympy.Expr or str
        A polynomial in ``x`` with rational coefficients (``x**3`` for Duffing, textbook
        Eq. (5.4); ``"x^2"`` for textbook Exercise 5.3).
    order : int
        Number of steps, ``1 <= order <= 4`` (for higher orders use
        :func:`oscillators.asymptotics.lindstedt`).

    Returns
    -------
    VariationalResult
        The ``steps`` with every intermediate expression, and ``omega_terms``/``x_terms``
        (equal to those of ``lindstedt(g, order)``).

    Raises
    ------
    ValueError
        For a ``g`` that is not a polynomial in ``x`` or an order outside [1, 4].

    Examples
    --------
    >>> r = variational("x**3", order=2)
    >>> r.steps[0].resonant          # textbook: 2*omega_1*a - (3/4)*eps*a**3
    -3*a**3*epsilon/4 + 2*a*omega_1
    >>> r.steps[1].resonant          # textbook Exercise 5.2
    3*a**5*epsilon**2/64 - a**3*epsilon*omega_1/16 + a*omega_1**2 + 2*a*omega_2
    >>> r.omega_terms
    [1, 3*a**2*epsilon/8, -21*a**4*epsilon**2/256]
    """
    order = val.integer("order", order, low=1)
    if order > MAX_ORDER:
        raise ValueError(f"order must be an integer in [1, {MAX_ORDER}], got {order}")
    expr = to_expression(g, {"x": X}, "g")
    rational_coefficients(expr)
    expr = sp.nsimplify(sp.expand(expr), rational=True)
    omegas: list[sp.Expr] = [sp.Integer(1)]
    xs: list[sp.Expr] = [A * sp.cos(TAU)]
    steps = []
    for k in range(1, order + 1):
        step = _step(expr, k, omegas, xs)
        steps.append(step)
        omegas.append(step.omega)
        xs.append(step.x)
    return VariationalResult(
        g=expr,
        lagrangian=action_integrand(expr),
        steps=steps,
        omega_terms=omegas,
        x_terms=xs,
    )
