"""The oscillators of the chapter as :class:`~oscillators.systems.System` objects.

Every factory returns the textbook's dimensionless form ``x'' = accel(x, v)`` with a
vectorised ``accel``, its analytic Jacobian, the potential or first integral where one
exists, the equation in LaTeX and a stiffness hint for :func:`oscillators.simulate`.
Parameters are validated: a bad value raises ``ValueError`` naming the parameter and its
admissible range.

Friction models (Coulomb, stick-slip, Froude's pendulum) are non-smooth and live in
:mod:`oscillators.nonsmooth`.

Examples
--------
>>> s = duffing(0.5)
>>> float(s.accel(1.0, 0.0))
-1.5
>>> [float(d) for d in s.jac(1.0, 0.0)]
[-2.5, 0.0]
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from . import _validate as val
from .systems import System

__all__ = [
    "PointOnCurve",
    "WeaklyNonlinear",
    "damped_pendulum",
    "duffing",
    "harmonic",
    "lienard_system",
    "linear_damped",
    "pendulum",
    "point_on_curve",
    "quadratic",
    "rayleigh",
    "rotating_hoop",
    "turbulent",
    "van_der_pol",
    "weakly_nonlinear",
]

Array = np.ndarray


# -- helpers ----------------------------------------------------------------------------
def _zeros(*args: Any) -> Array | float:
    """Zeros of the broadcast shape of ``args`` (a float for scalar input)."""
    shape = np.broadcast(*[np.asarray(a) for a in args]).shape
    return 0.0 if shape == () else np.zeros(shape)


def _sym(expr: Any, name: str, allowed: tuple[str, ...]) -> sp.Expr:
    """Check that a sympy expression uses only the symbols named in ``allowed``."""
    expr = sp.sympify(expr) if isinstance(expr, (int, float)) else expr
    extra = {s.name for s in expr.free_symbols} - set(allowed)
    if extra:
        raise ValueError(
            f"{name} may only contain the symbols {', '.join(allowed)}, got {sorted(extra)}"
        )
    return expr


def _lambdify(expr: sp.Expr, names: tuple[str, ...]) -> Callable[..., Any]:
    """A vectorised numpy function of the symbols named in ``names``."""
    syms = {s.name: s for s in expr.free_symbols}
    args = [syms.get(n, sp.Symbol(n)) for n in names]
    fn = sp.lambdify(args, expr, modules="numpy")

    def call(*vals: Any) -> Any:
        out = np.asarray(fn(*vals), dtype=float)
        return out + _zeros(*vals)

    return call


def _function_of_x(obj: Any, name: str, nderiv: int) -> tuple[list[Callable | None], Any]:
    """Callables ``[h, h', ..., h^(nderiv)]`` of x from a sympy expression or a callable.

    For a callable only ``h`` itself is known; the derivatives are None.
    """
    if isinstance(obj, (sp.Basic, int, float)):
        expr = _sym(sp.sympify(obj), name, ("x",))
        # a real x, so that e.g. d|x|/dx = sign(x) can be turned into numpy code
        x = sp.Symbol("x", real=True)
        expr = expr.subs({s: x for s in expr.free_symbols if s.name == "x"})
        derivs = [sp.diff(expr, x, k) for k in range(nderiv + 1)]
        return [_lambdify(d, ("x",)) for d in derivs], expr
    if callable(obj):
        return [obj] + [None] * nderiv, None
    raise ValueError(f"{name} must be a sympy expression in x or a callable, got {obj!r}")


def _term(coef: float, term: str) -> str:
    """``" + 0.5\\,x^3"`` or ``" - 0.5\\,x^3"``: a signed LaTeX term."""
    sign = "-" if coef < 0 else "+"
    return f" {sign} {abs(coef):g}\\,{term}"


def _latex(expr: Any, fallback: str) -> str:
    return sp.latex(expr) if expr is not None else fallback


def _damping_stiffness(delta: float) -> float:
    """Ratio of the two decay rates of ``x'' + 2 delta x' + x = 0`` (1 if underdamped)."""
    d = abs(delta)
    if d <= 1:
        return 1.0
    return (d + math.sqrt(d * d - 1)) ** 2


# -- conservative oscillators -------------------------------------------------------------
def harmonic() -> System:
    """The linear oscillator ``x'' + x = 0`` (a reference for tests).

    Examples
    --------
    >>> float(harmonic().energy(1.0, 0.0))
    0.5
    """
    return System(
        "harmonic",
        lambda x, v: -np.asarray(x, dtype=float) + _zeros(x, v),
        params={},
        jac=lambda x, v: (-1.0 + _zeros(x, v), _zeros(x, v)),
        potential=lambda x: 0.5 * np.asarray(x, dtype=float) ** 2,
        conservative=True,
        equation=r"\ddot x + x = 0",
    )


def duffing(eps: float) -> System:
    """Duffing's oscillator ``x'' + x + eps x^3 = 0`` (textbook Eq. (5.1)).

    Parameters
    ----------
    eps : float
        Any finite real number: ``eps > 0`` hardening, ``eps < 0`` softening spring.

    Examples
    --------
    >>> s = duffing(-1 / 6)
    >>> round(float(s.potential(1.0)), 6)
    0.458333
    """
    eps = val.finite("eps", eps)
    return System(
        "Duffing",
        lambda x, v: -x - eps * np.asarray(x, dtype=float) ** 3 + _zeros(x, v),
        params={"eps": eps},
        jac=lambda x, v: (
            -1.0 - 3.0 * eps * np.asarray(x, dtype=float) ** 2 + _zeros(x, v),
            _zeros(x, v),
        ),
        potential=lambda x: 0.5 * np.square(x) + 0.25 * eps * np.asarray(x, float) ** 4,
        conservative=True,
        equation=r"\ddot x + x" + _term(eps, "x^3") + " = 0",
    )


def quadratic(eps: float) -> System:
    """The asymmetric spring ``x'' + x + eps x^2 = 0`` (textbook Exercise 5.3).

    Parameters
    ----------
    eps : float
        Any finite real number.

    Examples
    --------
    >>> round(float(quadratic(0.1).energy(1.0, 0.0)), 4)
    0.5333
    """
    eps = val.finite("eps", eps)
    return System(
        "quadratic spring",
        lambda x, v: -x - eps * np.asarray(x, dtype=float) ** 2 + _zeros(x, v),
        params={"eps": eps},
        jac=lambda x, v: (
            -1.0 - 2.0 * eps * np.asarray(x, dtype=float) + _zeros(x, v),
            _zeros(x, v),
        ),
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2 + eps * np.asarray(x, float) ** 3 / 3,
        conservative=True,
        equation=r"\ddot x + x" + _term(eps, "x^2") + " = 0",
    )


def pendulum(omega0: float = 1.0) -> System:
    """The mathematical pendulum ``phi'' + omega0^2 sin(phi) = 0`` (textbook Example 5.2).

    Parameters
    ----------
    omega0 : float
        The small-amplitude angular frequency, > 0.

    Examples
    --------
    >>> s = pendulum()
    >>> s.angle, float(s.potential(np.pi))
    (True, 2.0)
    """
    w2 = val.positive("omega0", omega0) ** 2
    return System(
        "pendulum",
        lambda x, v: -w2 * np.sin(x) + _zeros(x, v),
        params={"omega0": math.sqrt(w2)},
        jac=lambda x, v: (-w2 * np.cos(x) + _zeros(x, v), _zeros(x, v)),
        potential=lambda x: 2.0 * w2 * np.sin(0.5 * np.asarray(x, float)) ** 2,
        conservative=True,
        equation=r"\ddot\varphi + \omega_0^2\sin\varphi = 0",
        coordinate=r"\varphi",
        angle=True,
    )


def rotating_hoop(omega: float) -> System:
    """A bead on a hoop spinning about its vertical diameter (textbook Exercise 5.1).

    ``theta'' - omega^2 sin(theta) cos(theta) + sin(theta) = 0`` with the modified
    potential ``-cos(theta) + (omega^2/4) cos(2 theta)``.

    Parameters
    ----------
    omega : float
        Spin rate over the pendulum frequency, >= 0 (two off-axis minima for omega > 1).

    Examples
    --------
    >>> s = rotating_hoop(2.0)
    >>> round(float(s.accel(np.arccos(0.25), 0.0)), 12)
    0.0
    """
    w2 = val.nonnegative("omega", omega) ** 2
    return System(
        "rotating hoop",
        lambda x, v: np.sin(x) * (w2 * np.cos(x) - 1.0) + _zeros(x, v),
        params={"omega": math.sqrt(w2)},
        jac=lambda x, v: (
            w2 * np.cos(2 * np.asarray(x, float)) - np.cos(x) + _zeros(x, v),
            _zeros(x, v),
        ),
        potential=lambda x: -np.cos(x) + 0.25 * w2 * np.cos(2 * np.asarray(x, float)),
        conservative=True,
        equation=rf"\ddot\theta - {w2:g}\sin\theta\cos\theta + \sin\theta = 0",
        coordinate=r"\theta",
        angle=True,
    )


@dataclass(frozen=True, eq=False, repr=False)
class PointOnCurve(System):
    """A point mass on a frictionless curve ``y(x)`` (see :func:`point_on_curve`).

    Extra attributes: ``height`` (``y(x)``), ``slope`` (``y'(x)``), ``mass`` (the effective
    inertia ``1 + y'(x)^2``) and ``y_expr`` (the sympy expression or None).
    """

    height: Callable[[Array], Array] | None = None
    slope: Callable[[Array], Array] | None = None
    mass: Callable[[Array], Array] | None = None
    y_expr: Any = None


def point_on_curve(
    y: Any,
    g: float = 1.0,
    *,
    dy: Callable | None = None,
    d2y: Callable | None = None,
) -> PointOnCurve:
    """A point mass sliding on a frictionless curve ``y(x)`` under gravity.

    From the Lagrangian of textbook Example 5.3 (kinetic energy ``(1 + y'^2) v^2 / 2``,
    potential ``g y``): ``x'' = -(y' y'' v^2 + g y') / (1 + y'^2)``. The first integral is
    the energy ``(1 + y'^2) v^2 / 2 + g y(x)``; ``potential`` is ``g y(x)``.

    Parameters
    ----------
    y : sympy expression in ``x``, or callable
        The curve. For a callable, also pass its derivatives ``dy`` and ``d2y``.
    g : float
        Gravity in the chosen units, > 0.
    dy, d2y : callable, optional
        ``y'`` and ``y''`` when ``y`` is a callable (no analytic Jacobian then).

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> s = point_on_curve(x**2 / 2)          # a parabolic bowl
    >>> float(s.accel(1.0, 0.0)), float(s.energy(1.0, 1.0))
    (-0.5, 1.5)
    """
    g = val.positive("g", g)
    if isinstance(y, (sp.Basic, int, float)):
        expr = _sym(sp.sympify(y), "y", ("x",))
        xs = next((s for s in expr.free_symbols if s.name == "x"), sp.Symbol("x"))
        vs = sp.Symbol("v")
        y1, y2 = sp.diff(expr, xs), sp.diff(expr, xs, 2)
        acc = -(y1 * y2 * vs**2 + g * y1) / (1 + y1**2)
        h, h1 = _lambdify(expr, ("x",)), _lambdify(y1, ("x",))
        h2 = _lambdify(y2, ("x",))
        dfx, dfv = (_lambdify(sp.simplify(sp.diff(acc, s)), ("x", "v")) for s in (xs, vs))
        jac = lambda x, v: (dfx(x, v), dfv(x, v))  # noqa: E731
        eq = rf"(1 + y'^2)\ddot x + y'y''\dot x^2 + {g:g}\,y' = 0,\quad y = {sp.latex(expr)}"
    elif callable(y):
        if not (callable(dy) and callable(d2y)):
            raise ValueError("dy and d2y (callables y'(x), y''(x)) are required when y is callable")
        expr, h, h1, h2, jac = None, y, dy, d2y, None
        eq = r"(1 + y'^2)\ddot x + y'y''\dot x^2 + g\,y' = 0"
    else:
        raise ValueError(f"y must be a sympy expression in x or a callable, got {y!r}")

    def accel(x: Array, v: Array) -> Array:
        s1, s2 = np.asarray(h1(x), float), np.asarray(h2(x), float)
        return -(s1 * s2 * np.asarray(v, float) ** 2 + g * s1) / (1.0 + s1**2) + _zeros(x, v)

    def mass(x: Array) -> Array:
        return 1.0 + np.asarray(h1(x), float) ** 2

    return PointOnCurve(
        "point on curve",
        accel,
        params={"g": g},
        jac=jac,
        potential=lambda x: g * np.asarray(h(x), float),
        first_integral=lambda x, v: (
            0.5 * mass(x) * np.asarray(v, float) ** 2 + g * np.asarray(h(x), float)
        ),
        conservative=True,
        equation=eq,
        height=h,
        slope=h1,
        mass=mass,
        y_expr=expr,
    )


# -- dissipative oscillators -----------------------------------------------------------
def linear_damped(delta: float) -> System:
    """The linear damped oscillator ``x'' + 2 delta x' + x = 0``.

    Parameters
    ----------
    delta : float
        Damping ratio, any finite real (``delta < 0`` gives negative damping).

    Examples
    --------
    >>> float(linear_damped(0.1).accel(0.0, 1.0))
    -0.2
    """
    delta = val.finite("delta", delta)
    return System(
        "linear damped",
        lambda x, v: -np.asarray(x, float) - 2 * delta * np.asarray(v, float) + _zeros(x, v),
        params={"delta": delta},
        jac=lambda x, v: (-1.0 + _zeros(x, v), -2 * delta + _zeros(x, v)),
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2,
        conservative=delta == 0,
        stiffness=_damping_stiffness(delta),
        equation=r"\ddot x" + _term(2 * delta, r"\dot x") + " + x = 0",
    )


def damped_pendulum(delta: float) -> System:
    """The viscously damped pendulum ``phi'' + 2 delta phi' + sin(phi) = 0`` (Eq. (5.14)).

    Parameters
    ----------
    delta : float
        Lehr's damping ratio, >= 0.

    Examples
    --------
    >>> s = damped_pendulum(0.25)
    >>> float(s.accel(0.0, 1.0)), s.conservative
    (-0.5, False)
    """
    delta = val.nonnegative("delta", delta)
    return System(
        "damped pendulum",
        lambda x, v: -np.sin(x) - 2 * delta * np.asarray(v, float) + _zeros(x, v),
        params={"delta": delta},
        jac=lambda x, v: (-np.cos(x) + _zeros(x, v), -2 * delta + _zeros(x, v)),
        potential=lambda x: 2.0 * np.sin(0.5 * np.asarray(x, float)) ** 2,
        conservative=delta == 0,
        stiffness=_damping_stiffness(delta),
        equation=rf"\ddot\varphi + {2 * delta:g}\,\dot\varphi + \sin\varphi = 0",
        coordinate=r"\varphi",
        angle=True,
    )


def turbulent(c: float, potential: Any = None, *, force: Callable | None = None) -> System:
    """Quadratic ("turbulent") damping ``x'' + c|x'|x' + U'(x) = 0`` (Eq. (5.17), m = 1).

    Parameters
    ----------
    c : float
        Damping coefficient, >= 0 (the textbook's ``alpha = 2c``).
    potential : sympy expression in ``x``, or callable, optional
        ``U(x)``; the default is the linear spring ``x^2/2``. For a callable ``U`` also
        pass ``force`` (the restoring force ``-U'(x)``).
    force : callable, optional
        ``-U'(x)`` when ``potential`` is a callable.

    Examples
    --------
    >>> s = turbulent(0.5)
    >>> float(s.accel(0.0, -2.0)), float(s.potential(2.0))
    (2.0, 2.0)
    """
    c = val.nonnegative("c", c)
    if potential is None:
        potential = sp.Symbol("x") ** 2 / 2
    if callable(potential) and not isinstance(potential, sp.Basic):
        if not callable(force):
            raise ValueError("force (a callable -U'(x)) is required when potential is callable")
        u, du, d2u, expr = potential, (lambda x: -np.asarray(force(x), float)), None, None
    else:
        (u, du, d2u), expr = _function_of_x(potential, "potential", 2)

    def accel(x: Array, v: Array) -> Array:
        v = np.asarray(v, float)
        return -c * np.abs(v) * v - du(x) + _zeros(x, v)

    jac = None
    if d2u is not None:
        jac = lambda x, v: (-d2u(x) + _zeros(x, v), -2 * c * np.abs(v) + _zeros(x, v))  # noqa: E731
    return System(
        "turbulent damping",
        accel,
        params={"c": c},
        jac=jac,
        potential=u,
        conservative=c == 0,
        equation=rf"\ddot x + {c:g}\,|\dot x|\dot x + U'(x) = 0,\quad U = " + _latex(expr, "U(x)"),
    )


# -- self-excited and general oscillators --------------------------------------------------
def van_der_pol(mu: float) -> System:
    """Van der Pol's oscillator ``x'' + x + mu (x^2 - 1) x' = 0`` (textbook Eq. (5.20)).

    Parameters
    ----------
    mu : float
        Strength of the nonlinear damping, >= 0. The stiffness hint is ``max(1, mu)``.

    Examples
    --------
    >>> s = van_der_pol(10.0)
    >>> float(s.accel(0.0, 1.0)), s.stiffness
    (10.0, 10.0)
    """
    mu = val.nonnegative("mu", mu)

    def accel(x: Array, v: Array) -> Array:
        x, v = np.asarray(x, float), np.asarray(v, float)
        return -x - mu * (x * x - 1.0) * v

    def jac(x: Array, v: Array) -> tuple[Array, Array]:
        x, v = np.asarray(x, float), np.asarray(v, float)
        return -1.0 - 2.0 * mu * x * v, -mu * (x * x - 1.0) + _zeros(x, v)

    return System(
        "van der Pol",
        accel,
        params={"mu": mu},
        jac=jac,
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2,
        conservative=mu == 0,
        stiffness=max(1.0, mu),
        equation=rf"\ddot x + x + {mu:g}\,(x^2 - 1)\dot x = 0",
    )


def rayleigh(eps: float) -> System:
    """Rayleigh's oscillator ``x'' + x - eps (1 - x'^2/3) x' = 0`` (textbook Exercise 5.9).

    Parameters
    ----------
    eps : float
        Strength of the self-excitation, >= 0.

    Examples
    --------
    >>> round(float(rayleigh(0.1).accel(0.0, 1.0)), 12)
    0.066666666667
    """
    eps = val.nonnegative("eps", eps)

    def accel(x: Array, v: Array) -> Array:
        x, v = np.asarray(x, float), np.asarray(v, float)
        return -x + eps * (1.0 - v * v / 3.0) * v

    return System(
        "Rayleigh",
        accel,
        params={"eps": eps},
        jac=lambda x, v: (
            -1.0 + _zeros(x, v),
            eps * (1.0 - np.asarray(v, float) ** 2) + _zeros(x, v),
        ),
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2,
        conservative=eps == 0,
        stiffness=max(1.0, eps),
        equation=rf"\ddot x + x - {eps:g}\,(1 - \dot x^2/3)\dot x = 0",
    )


def lienard_system(f: Any, g: Any, *, stiffness: float = 1.0) -> System:
    """A Liénard system ``x'' + f(x) x' + g(x) = 0``.

    Parameters
    ----------
    f, g : sympy expressions in ``x``, or callables of ``x``
        Damping coefficient and restoring force. With sympy expressions the Jacobian is
        analytic; with callables it is left to finite differences (``jac`` is None).
    stiffness : float
        Stiffness hint for :func:`oscillators.simulate`, >= 1.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> s = lienard_system(2 * (x**2 - 1), x)     # van der Pol with mu = 2
    >>> float(s.accel(0.0, 1.0)), [float(d) for d in s.jac(1.0, 0.5)]
    (2.0, [-3.0, 0.0])
    """
    stiffness = val.in_range("stiffness", stiffness, 1.0)
    (f0, f1), fexpr = _function_of_x(f, "f", 1)
    (g0, g1), gexpr = _function_of_x(g, "g", 1)

    def accel(x: Array, v: Array) -> Array:
        return -np.asarray(f0(x), float) * np.asarray(v, float) - g0(x) + _zeros(x, v)

    jac = None
    if f1 is not None and g1 is not None:

        def jac(x: Array, v: Array) -> tuple[Array, Array]:
            v = np.asarray(v, float)
            return -f1(x) * v - g1(x) + _zeros(x, v), -f0(x) + _zeros(x, v)

    potential = None
    if gexpr is not None:
        xs = next((s for s in gexpr.free_symbols if s.name == "x"), sp.Symbol("x"))
        potential = _lambdify(sp.integrate(gexpr, (xs, 0, xs)), ("x",))
    eq = rf"\ddot x + \left({_latex(fexpr, 'f(x)')}\right)\dot x + {_latex(gexpr, 'g(x)')} = 0"
    return System(
        "Liénard", accel, params={}, jac=jac, potential=potential, stiffness=stiffness, equation=eq
    )


@dataclass(frozen=True, eq=False, repr=False)
class WeaklyNonlinear(System):
    """``x'' + x = eps f(x, v)`` (textbook Eq. (5.27)); see :func:`weakly_nonlinear`.

    Extra attributes: ``f`` (the vectorised callable ``f(x, v)``) and ``f_expr`` (the sympy
    expression in the symbols ``x``, ``v``, or None when ``f`` was given as a callable).
    """

    f: Callable[[Array, Array], Array] | None = None
    f_expr: Any = None


def weakly_nonlinear(f: Any, eps: float) -> WeaklyNonlinear:
    """The weakly nonlinear oscillator ``x'' + x = eps f(x, v)`` (textbook Eq. (5.27)).

    Parameters
    ----------
    f : sympy expression in the symbols ``x`` and ``v``, or callable ``f(x, v)``
        The perturbing force; a callable should be vectorised over numpy arrays.
    eps : float
        The small parameter, any finite real (0 gives the harmonic oscillator).

    Examples
    --------
    >>> import sympy as sp
    >>> x, v = sp.symbols("x v")
    >>> s = weakly_nonlinear(sp.sin(v), 0.1)         # textbook Exercise 5.8
    >>> s.f_expr, round(float(s.accel(0.0, np.pi / 2)), 12)
    (sin(v), 0.1)
    """
    eps = val.finite("eps", eps)
    if isinstance(f, (sp.Basic, int, float)):
        expr = _sym(sp.sympify(f), "f", ("x", "v"))
        # real symbols for the numerics, so that e.g. d|x|/dx = sign(x) becomes numpy code;
        # f_expr keeps the caller's symbols
        real = expr.subs({s: sp.Symbol(s.name, real=True) for s in expr.free_symbols})
        fn = _lambdify(real, ("x", "v"))
        syms = {s.name: s for s in real.free_symbols}
        fx = _lambdify(sp.diff(real, syms["x"]) if "x" in syms else sp.S(0), ("x", "v"))
        fv = _lambdify(sp.diff(real, syms["v"]) if "v" in syms else sp.S(0), ("x", "v"))
        jac = lambda x, v: (-1.0 + eps * fx(x, v), eps * fv(x, v))  # noqa: E731
        names = {sym: r"\dot x" for sym in expr.free_symbols if sym.name == "v"}
        eq = rf"\ddot x + x = {eps:g}\,\left({sp.latex(expr, symbol_names=names)}\right)"
    elif callable(f):
        expr, jac = None, None

        def fn(x: Array, v: Array) -> Array:
            return np.asarray(f(x, v), float) + _zeros(x, v)

        eq = rf"\ddot x + x = {eps:g}\,f(x, \dot x)"
    else:
        raise ValueError(f"f must be a sympy expression in x, v or a callable, got {f!r}")
    return WeaklyNonlinear(
        "weakly nonlinear",
        lambda x, v: -np.asarray(x, float) + eps * fn(x, v),
        params={"eps": eps},
        jac=jac,
        potential=lambda x: 0.5 * np.asarray(x, float) ** 2,
        conservative=eps == 0,
        stiffness=max(1.0, abs(eps)),
        equation=eq,
        f=fn,
        f_expr=expr,
    )
