"""First-order amplitude and frequency equations for ``x'' + x = eps*f(x, x')``.

Two-timing with the slow time ``eta = eps*tau`` (textbook Sec. 5.4) gives, with
``x ~ a(eta) cos(tau)``, the amplitude equation and the frequency correction of textbook
Eq. (5.31)::

    a_eta(a)  = -(1/2pi)   * integral_0^2pi f(a cos s, -a sin s) sin s ds
    omega1(a) = -(1/2pi a) * integral_0^2pi f(a cos s, -a sin s) cos s ds

**Convention.** Here ``omega1`` is the coefficient of ``eps``: the frequency is
``omega = 1 + eps*omega1(a)``. The textbook's ``omega_1`` in Eq. (5.31) includes the factor
``eps``; it equals ``eps * omega1`` here.

Closed forms are found exactly, by rules rather than a general-purpose integrator, for

* polynomials in ``x`` and ``v`` (exact Fourier averages of ``cos**q * sin**p``);
* a factor ``sin``/``cos`` of a multiple of ``x`` or of ``v`` times such a polynomial, by the
  Jacobi–Anger expansion (``f = sin(v)`` gives ``J1(a)``, textbook Exercise 5.8);
* ``Abs`` and ``sign`` of ``x``, ``v`` (or products of them): the period is split where the
  argument changes sign and each piece is integrated exactly (textbook Exercise 5.10).

Anything else, and any Python callable ``f(x, v)``, is averaged numerically, vectorised over
amplitudes (Gauss–Legendre on the quarters of the period, adaptive ``quad_vec`` when that
does not converge); then ``closed_form`` is False and ``a_eta``/``omega1`` are callables.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable
from dataclasses import dataclass, field
from math import comb
from typing import Any

import numpy as np
import sympy as sp
from scipy.integrate import quad_vec, solve_ivp
from scipy.optimize import brentq

from oscillators.core import validate as val
from oscillators.core.formula import to_expression
from oscillators.core.symbols import TAU, A, V, X
from oscillators.core.system import System

__all__ = ["AveragingResult", "CycleAmplitude", "CycleList", "averaging"]

A0 = sp.Symbol("a_0", positive=True)

ETA = sp.Symbol("eta", nonnegative=True)

DEFAULT_A_MAX = 12.0

Array = np.ndarray


# ---------------------------------------------------------------------------------------
# Exact period averages
# ---------------------------------------------------------------------------------------
def _fourier_sin_cos(p: int, q: int) -> dict[int, sp.Expr]:
    """Exponential Fourier coefficients c_n of sin(s)**p * cos(s)**q."""
    counts: dict[int, int] = {}
    for j in range(p + 1):
        for k in range(q + 1):
            n = 2 * j - p + 2 * k - q
            counts[n] = counts.get(n, 0) + comb(p, j) * (-1) ** (p - j) * comb(q, k)
    scale = sp.Integer(1) / (sp.Integer(2) ** (p + q) * sp.I**p)
    return {n: c * scale for n, c in counts.items() if c}


def _bessel_mean(func: type, kind: str, z: sp.Expr, n: int) -> sp.Expr:
    """Mean over a period of func(z*trig(s)) * exp(i*n*s) (Jacobi–Anger)."""
    phase = sp.I ** (-n) if kind == "cos" else sp.Integer(1)
    plus = phase * sp.besselj(-n, z)
    minus = phase * sp.besselj(-n, -z)
    if func is sp.sin:
        return (plus - minus) / (2 * sp.I)
    return (plus + minus) / 2


def _term_mean(term: sp.Expr) -> sp.Expr | None:
    """Period average of one product term, or None if it has no rule."""
    coeff: sp.Expr = sp.Integer(1)
    p = q = 0
    bessel: tuple[type, str, sp.Expr] | None = None
    for factor in sp.Mul.make_args(term):
        if not factor.has(TAU):
            coeff *= factor
            continue
        base, exp = factor.as_base_exp()
        if exp.is_Integer and exp > 0 and base in (sp.sin(TAU), sp.cos(TAU)):
            if base == sp.sin(TAU):
                p += int(exp)
            else:
                q += int(exp)
        elif exp == 1 and bessel is None and isinstance(base, (sp.sin, sp.cos)):
            arg = base.args[0]
            for kind, trig in (("sin", sp.sin(TAU)), ("cos", sp.cos(TAU))):
                z = arg / trig
                if not z.has(TAU):
                    bessel = (type(base), kind, z)
                    break
            else:
                return None
        else:
            return None
    coefficients = _fourier_sin_cos(p, q)
    if bessel is None:
        return coeff * coefficients.get(0, sp.Integer(0))
    func, kind, z = bessel
    total = sum((c * _bessel_mean(func, kind, z, n) for n, c in coefficients.items()), sp.S.Zero)
    return coeff * total


def _piecewise_mean(expr: sp.Expr) -> sp.Expr | None:
    """Average of an integrand with Abs/sign, split where their arguments change sign."""
    atoms = expr.atoms(sp.Abs, sp.sign)
    period = 2 * sp.pi
    breaks: set[sp.Expr] = {sp.Integer(0), period}
    for atom in atoms:
        arg = atom.args[0]
        if arg.free_symbols != {TAU}:
            return None
        zeros = sp.solveset(arg, TAU, sp.Interval(0, period))
        if not isinstance(zeros, sp.FiniteSet):
            return None
        breaks |= set(zeros)
    points = sorted(breaks, key=float)
    total: sp.Expr = sp.S.Zero
    for lo, hi in itertools.pairwise(points):
        mid = (lo + hi) / 2
        rep = {}
        for atom in atoms:
            arg = atom.args[0]
            s = int(np.sign(float(arg.subs(TAU, mid))))
            rep[atom] = s * arg if isinstance(atom, sp.Abs) else sp.Integer(s)
        piece = sp.expand(expr.xreplace(rep))
        if piece.has(sp.Abs, sp.sign):
            return None
        poly = piece.as_poly(sp.sin(TAU), sp.cos(TAU))
        if poly is None or any(c.has(TAU) for c in poly.coeffs()):
            return None
        value = sp.integrate(piece, (TAU, lo, hi))
        if value.has(sp.Integral):
            return None
        total += value
    return total / period


def _closed_mean(expr: sp.Expr) -> sp.Expr | None:
    """(1/2pi) * integral over a period of an expression in tau, or None."""
    expr = sp.expand(expr)
    if expr.has(sp.Abs, sp.sign):
        return _piecewise_mean(expr)
    total: sp.Expr = sp.S.Zero
    for term in sp.Add.make_args(expr):
        mean = _term_mean(term)
        if mean is None:
            return None
        total += mean
    total = sp.expand(total)
    return None if total.has(sp.I) else total


def _tidy(expr: sp.Expr) -> sp.Expr:
    expr = sp.expand(expr)
    if expr.is_polynomial(A):
        return sp.factor_terms(sp.together(expr))
    return expr


# ---------------------------------------------------------------------------------------
# Quadrature for callables
# ---------------------------------------------------------------------------------------
def _vectorised(func: Callable[[Array, Array], Any]) -> Callable[[Array, Array], Array]:
    """Check f on sample points; wrap it with np.vectorize if it rejects arrays."""
    xs = np.array([0.3, -1.2, 2.0])
    vs = np.array([0.7, 0.4, -1.5])
    try:
        with np.errstate(all="ignore"):
            out = np.asarray(func(xs, vs), dtype=float)
        if out.shape not in ((), xs.shape):
            raise TypeError
        wrapped = func
    except Exception:
        wrapped = np.vectorize(func, otypes=[float])
        try:
            out = np.asarray(wrapped(xs, vs), dtype=float)
        except Exception as exc:
            raise ValueError(f"f must be callable as f(x, v) with numbers: {exc}") from None
    if not np.all(np.isfinite(out)):
        raise ValueError("f(x, v) must return finite real numbers")

    def call(x: Array, v: Array) -> Array:
        return np.broadcast_to(np.asarray(wrapped(x, v), dtype=float), np.shape(x))

    return call


def _gauss_quarters(n: int) -> tuple[Array, Array]:
    """Gauss–Legendre nodes and weights with n points on each quarter of [0, 2pi]."""
    x, w = np.polynomial.legendre.leggauss(n)
    half = np.pi / 4
    nodes = np.concatenate([half * (x + 1) + q * np.pi / 2 for q in range(4)])
    return nodes, np.tile(half * w, 4)


_COARSE = _gauss_quarters(40)

_FINE = _gauss_quarters(80)


def _quadrature_means(func: Callable[[Array, Array], Array]) -> tuple[Callable, Callable]:
    """Numerical a_eta(a) and omega1(a) (vectorised over a).

    Gauss–Legendre rules on the four quarters of the period (kinks of ``|x|``, ``|v|`` and
    jumps of ``sign(v)`` sit at their ends) with 40 and 80 nodes; when the two disagree,
    adaptive quadrature (``quad_vec``) takes over.
    """
    points = (np.pi / 2, np.pi, 3 * np.pi / 2)

    def gauss(amps: Array, rule: tuple[Array, Array], weight: Callable) -> Array:
        nodes, weights = rule
        x = amps[:, None] * np.cos(nodes)
        v = -amps[:, None] * np.sin(nodes)
        return (func(x, v) * weight(nodes)) @ weights / (2 * np.pi)

    def mean(amps: Array, weight: Callable[[Any], Any]) -> Array:
        amps = np.atleast_1d(np.asarray(amps, dtype=float))
        coarse, fine = gauss(amps, _COARSE, weight), gauss(amps, _FINE, weight)
        scale = np.maximum(1.0, np.abs(fine))
        if np.all(np.isfinite(fine)) and np.all(np.abs(fine - coarse) <= 1e-12 * scale):
            return fine

        def integrand(s: float) -> Array:
            return func(amps * np.cos(s), -amps * np.sin(s)) * weight(s)

        value, _ = quad_vec(integrand, 0.0, 2 * np.pi, epsabs=1e-12, epsrel=1e-10, points=points)
        return np.asarray(value, dtype=float) / (2 * np.pi)

    def a_eta(amps: Array) -> Array:
        return -mean(amps, np.sin)

    def omega1(amps: Array) -> Array:
        amps = np.atleast_1d(np.asarray(amps, dtype=float))
        return -mean(amps, np.cos) / amps

    return a_eta, omega1


def _lambdify(expr: sp.Expr) -> Callable[[Array], Array]:
    fn = sp.lambdify(A, expr, modules=["scipy", "numpy"])

    def call(amps: Array) -> Array:
        amps = np.atleast_1d(np.asarray(amps, dtype=float))
        return np.broadcast_to(np.asarray(fn(amps), dtype=float), amps.shape).copy()

    return call


# ---------------------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CycleAmplitude:
    """A limit cycle of the averaged equation: a positive zero of ``a_eta``.

    Attributes
    ----------
    amplitude : float
        The zero ``a*`` of ``a_eta``.
    slope : float
        ``a_eta'(a*)``.
    stable : bool
        True when ``slope < 0`` (nearby amplitudes are attracted).
    """

    amplitude: float
    slope: float
    stable: bool


class CycleList(list):
    """The limit-cycle amplitudes on the default range ``(0, 12]``, as a list.

    Call it to search another range: ``result.cycles(a_max=30)``.
    """

    def __init__(self, items: list[CycleAmplitude], finder: Callable[..., CycleList]):
        super().__init__(items)
        self._finder = finder

    def __call__(
        self, a_max: float = DEFAULT_A_MAX, *, a_min: float | None = None, samples: int = 600
    ) -> CycleList:
        """Search ``[a_min, a_max]`` (``a_min`` defaults to ``a_max * 1e-4``)."""
        return self._finder(a_max=a_max, a_min=a_min, samples=samples)

    @property
    def amplitudes(self) -> list[float]:
        """The amplitudes only."""
        return [c.amplitude for c in self]


@dataclass(frozen=True)
class AveragingResult:
    """First-order averaging of ``x'' + x = eps*f(x, v)`` (textbook Eq. (5.31)).

    Attributes
    ----------
    f : sympy.Expr or None
        The nonlinearity in ``x`` and ``v``, when it was given symbolically.
    a_eta : sympy.Expr or callable
        ``da/d(eta)`` as a function of the amplitude ``a`` (``eta = eps*tau``).
    omega1 : sympy.Expr or callable
        The frequency correction per unit ``eps``: ``omega = 1 + eps*omega1(a)``.
    closed_form : bool
        True when ``a_eta`` and ``omega1`` are SymPy expressions in ``symbol``.
    symbol : sympy.Symbol
        The amplitude symbol of the closed forms.
    amplitude_law : sympy.Expr or None
        The solution ``a(eta)`` with ``a(0) = a_0`` (symbols ``a_0``, ``eta``) when the
        amplitude equation is of Bernoulli type ``p*a - q*a**n`` (van der Pol: textbook
        Eq. (5.33)).
    cycles : CycleList
        (property) The limit-cycle amplitudes in ``(0, 12]``, each a
        :class:`CycleAmplitude`; ``cycles(a_max=...)`` searches another range.

    Methods ``a_eta_at``, ``omega1_at``, ``frequency_at`` evaluate the equations at numbers;
    ``envelope(a0, eta)`` solves the amplitude equation.
    """

    f: sp.Expr | None
    a_eta: sp.Expr | Callable[[Any], Any]
    omega1: sp.Expr | Callable[[Any], Any]
    closed_form: bool
    symbol: sp.Symbol
    amplitude_law: sp.Expr | None
    _a_eta: Callable[[Array], Array] = field(repr=False)
    _omega1: Callable[[Array], Array] = field(repr=False)
    _slope: Callable[[Array], Array] | None = field(repr=False)
    _bernoulli: tuple[float, float, float] | None = field(repr=False)

    # -- values -----------------------------------------------------------------------
    @staticmethod
    def _amplitudes(a: Any, *, strict: bool) -> Array:
        arr = val.real_array("a", a)
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"a must contain finite numbers only, got {a!r}")
        if strict and np.any(arr <= 0):
            raise ValueError(f"a must be > 0, got {a!r}")
        if np.any(arr < 0):
            raise ValueError(f"a must be >= 0, got {a!r}")
        return arr

    def a_eta_at(self, a: Any) -> Array | float:
        """``a_eta`` at amplitudes ``a >= 0`` (float for a scalar)."""
        arr = self._amplitudes(a, strict=False)
        out = self._a_eta(arr.ravel()).reshape(arr.shape)
        return float(out) if out.ndim == 0 else out

    def omega1_at(self, a: Any) -> Array | float:
        """``omega1`` at amplitudes ``a > 0``; the frequency is ``1 + eps*omega1``."""
        arr = self._amplitudes(a, strict=True)
        out = self._omega1(arr.ravel()).reshape(arr.shape)
        return float(out) if out.ndim == 0 else out

    def frequency_at(self, a: Any, eps: float) -> Array | float:
        """First-order frequency ``1 + eps*omega1(a)``."""
        e = val.finite("eps", eps)
        return 1.0 + e * np.asarray(self.omega1_at(a))[()]

    # -- limit cycles -----------------------------------------------------------------
    def _slope_at(self, amp: float) -> float:
        if self._slope is not None:
            return float(self._slope(np.array([amp]))[0])
        h = 1e-5 * max(1.0, amp)
        up, down = self._a_eta(np.array([amp + h, amp - h]))
        return float((up - down) / (2 * h))

    def find_cycles(
        self, a_max: float = DEFAULT_A_MAX, *, a_min: float | None = None, samples: int = 600
    ) -> CycleList:
        """Positive zeros of ``a_eta`` in ``[a_min, a_max]``.

        Zeros are bracketed by sign changes of ``a_eta`` on ``samples`` equally spaced
        amplitudes and refined with ``brentq``; a zero where ``a_eta`` touches zero
        without changing sign (a semi-stable cycle) is not reported, and an ``a_eta``
        that vanishes identically (a conservative ``f``) has no isolated cycles.
        """
        a_max = val.positive("a_max", a_max)
        a_min = a_max * 1e-4 if a_min is None else val.positive("a_min", a_min)
        if a_min >= a_max:
            raise ValueError(f"a_min must be < a_max, got {a_min} >= {a_max}")
        samples = val.integer("samples", samples, low=10)
        grid = np.linspace(a_min, a_max, samples)
        values = self._a_eta(grid)

        def scalar(s: float) -> float:
            return float(self._a_eta(np.array([s]))[0])

        tol = 1e-12 * max(1.0, float(np.max(np.abs(values))))
        signs = np.where(np.abs(values) <= tol, 0.0, np.sign(values))
        nonzero = np.flatnonzero(signs)
        roots = [
            brentq(scalar, grid[i], grid[j], xtol=1e-13, rtol=1e-13)
            for i, j in itertools.pairwise(nonzero)
            if signs[i] != signs[j]
        ]
        cycles = []
        for r in sorted(roots):
            slope = self._slope_at(r)
            cycles.append(CycleAmplitude(amplitude=r, slope=slope, stable=slope < 0))
        return CycleList(cycles, self.find_cycles)

    @functools.cached_property
    def cycles(self) -> CycleList:
        """Limit-cycle amplitudes in ``(0, 12]``; call ``cycles(a_max=...)`` for others."""
        return self.find_cycles()

    # -- the slow evolution -----------------------------------------------------------
    def envelope(self, a0: float, eta: Any) -> Array | float:
        """Amplitude ``a(eta)`` from ``a(0) = a0`` (``eta = eps*tau``, ``tau ~ t``).

        Uses the closed Bernoulli solution where ``amplitude_law`` exists (textbook
        Eq. (5.33) for van der Pol), otherwise integrates ``a_eta`` with ``solve_ivp``.
        An amplitude that reaches zero stays there.
        """
        a0 = val.positive("a0", a0)
        etas = val.real_array("eta", eta)
        if not np.all(np.isfinite(etas)) or np.any(etas < 0):
            raise ValueError(f"eta must contain finite numbers >= 0, got {eta!r}")
        flat = etas.ravel()
        if self._bernoulli is not None:
            out = _bernoulli_values(*self._bernoulli, a0, flat)
        else:
            out = self._envelope_numeric(a0, flat)
        out = out.reshape(etas.shape)
        return float(out) if out.ndim == 0 else out

    def _envelope_numeric(self, a0: float, etas: Array) -> Array:
        order = np.argsort(etas)
        t_eval = etas[order]
        out = np.zeros_like(t_eval)
        if t_eval.size == 0 or t_eval[-1] == 0:
            out[:] = a0
            return out[np.argsort(order)]

        def rhs(_: float, y: Array) -> Array:
            return self._a_eta(np.maximum(y, 0.0))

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


def _bernoulli_values(p: float, q: float, k: float, a0: float, etas: Array) -> Array:
    """a(eta) for a' = p*a - q*a**(k+1) (k = 0: a' = p*a), via z = a**(-k)."""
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


def _bernoulli(a_eta: sp.Expr) -> tuple[sp.Expr, tuple[float, float, float]] | None:
    """Recognise a_eta = p*a - q*a**n; return (law a(eta), (p, q, n - 1))."""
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


# ---------------------------------------------------------------------------------------
# Entry point
# ---------------------------------------------------------------------------------------
def _amplitude_symbol(a: Any) -> sp.Symbol:
    if a is None:
        return A
    if isinstance(a, str) and a.isidentifier():
        return sp.Symbol(a, positive=True)
    if isinstance(a, sp.Symbol):
        return a
    raise ValueError(f"a must be None, a SymPy Symbol or a symbol name, got {a!r}")


def _as_input(f: Any) -> sp.Expr | Callable[[Array, Array], Any]:
    if isinstance(f, System):
        expr = getattr(f, "f_expr", None)
        if expr is not None:
            return expr
        func = getattr(f, "f", None)
        if callable(func):
            return func
        raise ValueError(
            "f: this System carries no nonlinearity f(x, v); build it with weakly_nonlinear(f, eps)"
        )
    if isinstance(f, (str, sp.Basic, int, float)) and not isinstance(f, bool):
        return f
    if callable(f):
        return f
    raise ValueError(f"f must be a SymPy expression, a formula string or a callable, got {f!r}")


def averaging(f: Any, *, a: Any = None) -> AveragingResult:
    """First-order amplitude and frequency equations of ``x'' + x = eps*f(x, x')``.

    Parameters
    ----------
    f : sympy.Expr, str, callable or System
        The nonlinearity ``f(x, v)`` with ``v = x'``: a SymPy expression in symbols named
        ``x`` and ``v``, a formula string such as ``"(1 - x^2)*v"`` (parsed with a
        whitelist), a vectorised callable ``f(x, v)``, or a system made by
        ``weakly_nonlinear`` (its ``f_expr``, else its ``f``).
    a : sympy.Symbol or str, optional
        The amplitude symbol to use in closed forms (default: positive symbol ``a``).

    Returns
    -------
    AveragingResult
        ``a_eta``, ``omega1`` (frequency ``1 + eps*omega1``; the textbook's ``omega_1`` is
        ``eps*omega1``), ``closed_form``, ``cycles``, ``envelope`` ...

    Raises
    ------
    ValueError
        If ``f`` depends on anything but ``x`` and ``v``, is not callable, or returns
        non-finite values.

    Examples
    --------
    >>> r = averaging("(1 - x**2)*v")        # van der Pol, textbook Eq. (5.32)
    >>> r.a_eta, r.omega1
    (a*(4 - a**2)/8, 0)
    >>> [(round(c.amplitude, 6), c.stable) for c in r.cycles]
    [(2.0, True)]
    >>> round(r.envelope(4.0, 1.0), 6)
    2.350356
    """
    symbol = _amplitude_symbol(a)
    source = _as_input(f)
    if callable(source) and not isinstance(source, sp.Basic):
        a_num, w_num = _quadrature_means(_vectorised(source))
        return AveragingResult(None, a_num, w_num, False, symbol, None, a_num, w_num, None, None)

    expr = to_expression(source, {"x": X, "v": V}, "f", functions=True)
    on_circle = expr.xreplace({X: A * sp.cos(TAU), V: -A * sp.sin(TAU)})
    mean_sin = _closed_mean(on_circle * sp.sin(TAU))
    mean_cos = _closed_mean(on_circle * sp.cos(TAU)) if mean_sin is not None else None
    if mean_sin is None or mean_cos is None:
        func = sp.lambdify((X, V), expr, modules=["scipy", "numpy"])
        a_num, w_num = _quadrature_means(_vectorised(func))
        return AveragingResult(expr, a_num, w_num, False, symbol, None, a_num, w_num, None, None)

    a_eta = _tidy(-mean_sin)
    omega1 = _tidy(-mean_cos / A)
    law = _bernoulli(a_eta)
    rename = {A: symbol}
    return AveragingResult(
        f=expr,
        a_eta=a_eta.xreplace(rename),
        omega1=omega1.xreplace(rename),
        closed_form=True,
        symbol=symbol,
        amplitude_law=None if law is None else law[0],
        _a_eta=_lambdify(a_eta),
        _omega1=_lambdify(omega1),
        _slope=_lambdify(sp.diff(a_eta, A)),
        _bernoulli=None if law is None else law[1],
    )
